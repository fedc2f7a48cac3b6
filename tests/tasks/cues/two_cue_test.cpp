// Tests of the two-cue timeline: the event table gives exactly the specified channel values, the
// reward and its pulses share step 29, and trial types come with the configured frequencies.
#include "cac/tasks/cues/two_cue.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "cac/base/error.h"

namespace cac::tasks {
namespace {

// One trial (with its gap) from a fresh stream: the channels start at 0.
std::vector<CueObservation> run_trial(const TwoCueParams& p, TrialType type) {
  TwoCueStream s(p);
  s.begin_trial(type);
  std::vector<CueObservation> out;
  for (int k = 0; k < s.period(); ++k) out.push_back(s.next());
  return out;
}

double expected_channel(int step, int event_step, double decay, bool present) {
  if (!present || step < event_step) return 0.0;
  return std::pow(decay, step - event_step);
}

TEST(two_cue, ChannelsFollowTheEventTableAndDecay) {
  const TwoCueParams p;
  for (TrialType type : {TrialType::Both, TrialType::Cue2Omitted, TrialType::RewardOmitted}) {
    const TrialSpec spec = trial_spec(type);
    const auto obs = run_trial(p, type);
    ASSERT_EQ(obs.size(), static_cast<std::size_t>(p.trial_steps + p.gap_steps));
    for (int t = 0; t < static_cast<int>(obs.size()); ++t) {
      const auto& o = obs[static_cast<std::size_t>(t)];
      EXPECT_EQ(o.step, t);
      // Repeated multiplication vs pow: a few ulps.
      constexpr double kTol = 1e-12;
      EXPECT_NEAR(o.x[0], expected_channel(t, 14, 0.98, true), kTol)
          << enum_name(type) << " t=" << t;
      EXPECT_NEAR(o.x[1], expected_channel(t, 24, 0.98, spec.cue2), kTol)
          << enum_name(type) << " t=" << t;
      EXPECT_NEAR(o.x[2], expected_channel(t, 28, 0.98, spec.reward), kTol)
          << enum_name(type) << " t=" << t;
      EXPECT_NEAR(o.x[3], expected_channel(t, 29, 0.98, spec.reward), kTol)
          << enum_name(type) << " t=" << t;
      EXPECT_EQ(o.reward, (spec.reward && t == 29) ? 1.0 : 0.0) << enum_name(type) << " t=" << t;
      EXPECT_EQ(o.onset[0], t == 14);
      EXPECT_EQ(o.onset[1], spec.cue2 && t == 24);
      EXPECT_EQ(o.onset[2], spec.reward && t == 28);
      EXPECT_EQ(o.onset[3], spec.reward && t == 29);
    }
  }
}

TEST(two_cue, PostRewardPulseArrivesWithTheReward) {
  const auto obs = run_trial(TwoCueParams{}, TrialType::Both);
  EXPECT_EQ(obs[29].reward, 1.0);
  EXPECT_EQ(obs[29].x[static_cast<int>(Channel::PostReward)], 1.0);
  EXPECT_EQ(obs[28].x[static_cast<int>(Channel::PostReward)], 0.0);
  EXPECT_EQ(obs[28].x[static_cast<int>(Channel::PreReward)], 1.0);
  EXPECT_EQ(obs[28].reward, 0.0);
  EXPECT_EQ(obs[30].reward, 0.0);
}

TEST(two_cue, PrePulseAlwaysOptionGivesTheTimingPulseOnOmittedRewards) {
  TwoCueParams p;
  p.pre_pulse_always = true;
  const auto obs = run_trial(p, TrialType::RewardOmitted);
  EXPECT_EQ(obs[28].x[static_cast<int>(Channel::PreReward)], 1.0);
  EXPECT_EQ(obs[29].x[static_cast<int>(Channel::PostReward)], 0.0);
  EXPECT_EQ(obs[29].reward, 0.0);
  // The literal reading (default) gives neither pulse.
  const auto lit = run_trial(TwoCueParams{}, TrialType::RewardOmitted);
  for (const auto& o : lit) {
    EXPECT_EQ(o.x[2], 0.0);
    EXPECT_EQ(o.x[3], 0.0);
  }
}

TEST(two_cue, EventTableIsTheSingleSourceOfTiming) {
  TwoCueParams p;
  p.cue1_step = 3;
  p.cue2_step = 7;
  p.reward_step = 9;
  p.trial_steps = 12;
  p.gap_steps = 5;
  p.decay = 0.5;
  const auto obs = run_trial(p, TrialType::Both);
  ASSERT_EQ(obs.size(), 17U);
  EXPECT_EQ(obs[3].x[0], 1.0);
  EXPECT_EQ(obs[5].x[0], 0.25);
  EXPECT_EQ(obs[7].x[1], 1.0);
  EXPECT_EQ(obs[8].x[2], 1.0);
  EXPECT_EQ(obs[9].x[3], 1.0);
  EXPECT_EQ(obs[9].reward, 1.0);
  const auto table = event_table(p);
  ASSERT_EQ(table.size(), 5U);
  EXPECT_EQ(table[2].step, 8);  // pre-reward pulse one step before the reward
  EXPECT_EQ(table[3].step, 9);  // post-reward pulse with the reward
}

TEST(two_cue, ChannelsCarryOverIntoTheNextTrial) {
  const TwoCueParams p;
  TwoCueStream s(p);
  s.begin_trial(TrialType::Both);
  for (int k = 0; k < s.period(); ++k) s.next();
  EXPECT_TRUE(s.trial_done());
  s.begin_trial(TrialType::Cue2Omitted);
  const CueObservation& o = s.next();  // step 0 of trial 2 is 140 - 14 steps after cue 1
  EXPECT_NEAR(o.x[0], std::pow(0.98, 140 - 14), 1e-12);
  EXPECT_NEAR(o.x[3], std::pow(0.98, 140 - 29), 1e-12);
}

TEST(two_cue, StreamRefusesOverlappingTrials) {
  TwoCueStream s(TwoCueParams{});
  EXPECT_THROW(s.next(), RuntimeFailure);
  s.begin_trial(TrialType::Both);
  s.next();
  EXPECT_THROW(s.begin_trial(TrialType::Both), RuntimeFailure);
}

TEST(two_cue, TrialTypeFrequenciesConverge) {
  const TwoCueParams p;
  constexpr int kDraws = 200000;
  // 5 standard errors of a frequency near 0.6 with 2e5 draws: 5 * sqrt(0.24 / 2e5) = 0.0055.
  constexpr double kTol = 0.0055;
  for (std::uint64_t seed : {1ULL, 2ULL, 3ULL}) {
    Rng rng(seed);
    std::array<int, kNumTrialTypes> counts{};
    for (int i = 0; i < kDraws; ++i) ++counts[static_cast<std::size_t>(sample_trial_type(p, rng))];
    EXPECT_NEAR(counts[0] / double(kDraws), 0.6, kTol) << "seed " << seed;
    EXPECT_NEAR(counts[1] / double(kDraws), 0.2, kTol) << "seed " << seed;
    EXPECT_NEAR(counts[2] / double(kDraws), 0.2, kTol) << "seed " << seed;
  }
}

TEST(two_cue, ValidateNamesTheBadField) {
  auto expect_bad = [](auto mutate, const char* field) {
    TwoCueParams p;
    mutate(p);
    try {
      p.validate();
      ADD_FAILURE() << "no error for " << field;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  expect_bad([](TwoCueParams& p) { p.p_both = 0.7; }, "p_");
  expect_bad([](TwoCueParams& p) { p.decay = 1.5; }, "decay");
  expect_bad([](TwoCueParams& p) { p.reward_step = 0; }, "reward_step");
  expect_bad([](TwoCueParams& p) { p.cue2_step = 40; }, "cue2_step");
  expect_bad([](TwoCueParams& p) { p.gap_steps = -1; }, "gap_steps");
  EXPECT_NO_THROW(TwoCueParams{}.validate());
}

}  // namespace
}  // namespace cac::tasks

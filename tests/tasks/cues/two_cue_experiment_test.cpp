// Tests of the Figure 3 protocol on the simulated TD signals: the qualitative signatures of a
// reward-prediction learner, over 100 critics and several root seeds, and probe isolation.
// Assertions compare responses with margins in standard errors, never copied numbers.
#include "cac/tasks/cues/two_cue_experiment.h"

#include <cmath>
#include <map>
#include <tuple>
#include <utility>

#include <gtest/gtest.h>

#include "cac/base/error.h"
#include "cac/base/params.h"
#include "cac/core/critics/registry.h"

namespace cac::tasks {
namespace {

constexpr int kCue1 = 14;
constexpr int kCue2 = 24;
constexpr int kReward = 29;
constexpr std::array<std::uint64_t, 3> kSeeds = {1, 2, 3};
// Differences must exceed this many combined standard errors (a few false alarms in a
// thousand runs at worst; the real margins are far larger).
constexpr double kSigmas = 4.0;

// The full protocol (100 nets, early 100, late 400), computed once per critic, code and seed.
const CueResult& full_run(const std::string& critic, std::uint64_t seed,
                          InputCode code = InputCode::Paper) {
  static std::map<std::tuple<std::string, int, std::uint64_t>, CueResult> cache;
  const auto key = std::make_tuple(critic, static_cast<int>(code), seed);
  auto it = cache.find(key);
  if (it == cache.end()) {
    CueRun run;
    run.seed = seed;
    CueExperimentParams p;
    p.task.input_code = code;
    it = cache.emplace(key, run_cue_experiment(p, critic, run)).first;
  }
  return it->second;
}

// a - b > kSigmas standard errors (independent-SEM approximation; the probes share nets,
// which only makes the true error of the difference smaller when they correlate positively).
::testing::AssertionResult clearly_greater(double a, double sa, double b, double sb) {
  const double se = std::sqrt(sa * sa + sb * sb);
  if (a - b > kSigmas * se) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << a << " (±" << sa << ") is not clearly > " << b << " (±" << sb << ")";
}

// Late cue 1 above the predicted reward, and the predicted reward's response shrunk since early
// training (e, l: the early and late cue-2-given probes).
void expect_reward_prediction(const ProbeStats& e, const ProbeStats& l) {
  EXPECT_TRUE(clearly_greater(l.td_at(kCue1), l.sem_at(kCue1), l.td_at(kReward), l.sem_at(kReward)))
      << "late cue 1 vs late reward";
  EXPECT_TRUE(
      clearly_greater(e.td_at(kReward), e.sem_at(kReward), l.td_at(kReward), l.sem_at(kReward)))
      << "early vs late reward";
}

// Each gtest case runs in its own process under ctest, so every critic's full runs (3 seeds x
// 100 nets x 400 trials) are checked in one case to compute them once.
class cue_signatures_slow : public ::testing::TestWithParam<std::string> {};

TEST_P(cue_signatures_slow, HoldForEverySeed) {
  const std::string critic = GetParam();
  for (std::uint64_t seed : kSeeds) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const CueResult& r = full_run(critic, seed);
    const ProbeStats& e = r.at(CuePhase::Early, TrialType::Both);
    const ProbeStats& l = r.at(CuePhase::Late, TrialType::Both);
    // Early: a response at reward delivery, and a cue-1 response beginning to appear.
    EXPECT_TRUE(clearly_greater(e.td_at(kReward), e.sem_at(kReward), 0.0, 0.0)) << "early reward";
    EXPECT_TRUE(clearly_greater(e.td_at(kCue1), e.sem_at(kCue1), 0.0, 0.0)) << "early cue 1";
    // Late: a positive cue-1 response, larger than the response to the predicted reward, and
    // the predicted reward's response has shrunk since early training.
    EXPECT_TRUE(clearly_greater(l.td_at(kCue1), l.sem_at(kCue1), 0.0, 0.0)) << "late cue 1";
    expect_reward_prediction(e, l);
    if (critic == "tdlambda") {
      // TD(lambda) with a delay line times the expected reward: a dip where it is omitted,
      // deeper than at any other step of the trial.
      const ProbeStats& o = r.at(CuePhase::Late, TrialType::RewardOmitted);
      EXPECT_TRUE(clearly_greater(0.0, 0.0, o.td_at(kReward), o.sem_at(kReward))) << "omission dip";
      for (int t = 0; t < static_cast<int>(o.td_mean.size()); ++t) {
        if (t != kReward) {
          EXPECT_LT(o.td_at(kReward), o.td_at(t)) << "omission dip vs step " << t;
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(both_critics, cue_signatures_slow, ::testing::ValuesIn(figure_critics()),
                         [](const auto& param_info) { return param_info.param; });

// The cascade critic with a temporal code (docs/results.md §3, "Two-cue timing"): with the CSC
// all four signatures hold, the omission dip included; the paper's early cue-1 > cue-2 contrast
// is weak (4.9 SEM in seed 1, 3.4 in seed 2), so it is not asserted. With Ludvig et al.'s
// microstimuli the dip, the early reward response and the contrast hold, but cue 1 does not
// overtake the predicted reward within 400 trials.
struct TimedCase {
  InputCode code;
  bool full_prediction;  // late cue 1 > late reward, and the reward response shrinks
  bool contrast;         // early cue 1 > cue 2 (with the CSC only ~3-5 SEM: not asserted)
};
void PrintTo(const TimedCase& c, std::ostream* os) { *os << enum_name(c.code); }

class timed_cascade_slow : public ::testing::TestWithParam<TimedCase> {};

TEST_P(timed_cascade_slow, ShowsTheOmissionDip) {
  const TimedCase c = GetParam();
  for (std::uint64_t seed : kSeeds) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const CueResult& r = full_run("cascade", seed, c.code);
    const ProbeStats& e = r.at(CuePhase::Early, TrialType::Both);
    const ProbeStats& l = r.at(CuePhase::Late, TrialType::Both);
    const ProbeStats& o = r.at(CuePhase::Late, TrialType::RewardOmitted);
    EXPECT_TRUE(clearly_greater(e.td_at(kReward), e.sem_at(kReward), 0.0, 0.0)) << "early reward";
    if (c.contrast) {
      EXPECT_TRUE(clearly_greater(e.td_at(kCue1), e.sem_at(kCue1), e.td_at(kCue2), e.sem_at(kCue2)))
          << "early cue 1 vs cue 2";
    }
    EXPECT_TRUE(clearly_greater(0.0, 0.0, o.td_at(kReward), o.sem_at(kReward))) << "omission dip";
    if (!c.full_prediction) continue;
    expect_reward_prediction(e, l);
  }
}

INSTANTIATE_TEST_SUITE_P(codes, timed_cascade_slow,
                         ::testing::Values(TimedCase{InputCode::Csc, true, false},
                                           TimedCase{InputCode::Microstimulus, false, true}),
                         [](const auto& param_info) {
                           return std::string(enum_name(param_info.param.code));
                         });

// TD(lambda) on the chosen temporal code: with the CSC (its own code under `paper` too) the
// dip; on microstimuli as well.
TEST(timed_tdlambda_slow, ShowsTheOmissionDipOnEveryTemporalCode) {
  for (InputCode code : {InputCode::Csc, InputCode::Microstimulus}) {
    for (std::uint64_t seed : kSeeds) {
      SCOPED_TRACE(std::string(enum_name(code)) + " seed " + std::to_string(seed));
      const ProbeStats& o =
          full_run("tdlambda", seed, code).at(CuePhase::Late, TrialType::RewardOmitted);
      EXPECT_TRUE(clearly_greater(0.0, 0.0, o.td_at(kReward), o.sem_at(kReward)));
    }
  }
}

// Under `csc` TD(lambda) reads the same delay line as under `paper`: identical results.
TEST(timed_tdlambda_slow, CscIsItsPaperCode) {
  CueRun run;
  run.early = 5;
  run.late = 10;
  CueExperimentParams csc;
  csc.task.input_code = InputCode::Csc;
  EXPECT_EQ(run_cue_net(CueExperimentParams{}, "tdlambda", run, 2)[1][0].td,
            run_cue_net(csc, "tdlambda", run, 2)[1][0].td);
}

// Probes run on copies: the late probes are bit-identical whether or not early probes ran.
TEST(cue_protocol, ProbesDoNotChangeTheLearner) {
  CueRun run;
  run.early = 20;
  run.late = 40;
  for (InputCode code : {InputCode::Paper, InputCode::Csc, InputCode::Microstimulus}) {
    CueExperimentParams p;
    p.task.input_code = code;
    for (const std::string& c : figure_critics()) {
      const NetProbes with = run_cue_net(p, c, run, 3, true);
      const NetProbes without = run_cue_net(p, c, run, 3, false);
      for (std::size_t k = 0; k < kProbeTypes.size(); ++k) {
        EXPECT_EQ(with[1][k].td, without[1][k].td) << c << " " << enum_name(code);
        EXPECT_EQ(with[1][k].value, without[1][k].value) << c << " " << enum_name(code);
      }
    }
  }
}

// A net's result depends on (seed, net index) only.
TEST(cue_protocol, NetSeedsDeriveFromSeedAndIndex) {
  CueRun run;
  run.early = 5;
  run.late = 10;
  const CueExperimentParams p;
  EXPECT_EQ(run_cue_net(p, "cascade", run, 7)[1][0].td, run_cue_net(p, "cascade", run, 7)[1][0].td);
  EXPECT_NE(run_cue_net(p, "cascade", run, 7)[1][0].td, run_cue_net(p, "cascade", run, 8)[1][0].td);
  CueRun other = run;
  other.seed = 2;
  EXPECT_NE(run_cue_net(p, "cascade", run, 7)[1][0].td,
            run_cue_net(p, "cascade", other, 7)[1][0].td);
  // The aggregate over 3 nets is the mean of nets 0..2.
  run.nets = 3;
  const CueResult r = run_cue_experiment(p, "tdlambda", run);
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) sum += run_cue_net(p, "tdlambda", run, i)[1][0].td[kReward];
  EXPECT_NEAR(r.at(CuePhase::Late, TrialType::Both).td_at(kReward), sum / 3.0, 1e-15);
}

// Every registered critic runs the protocol (the list comes from the registry), each under its
// own keys "<kind>.*", which exist for the critics of the run only.
TEST(cue_protocol, AnyRegisteredCriticRuns) {
  CueRun run;
  run.nets = 2;
  run.early = 2;
  run.late = 4;
  const std::vector<std::string> all = core::critic_parts().names();
  const CueExperimentParams p(all);
  for (const std::string& kind : all) {
    const CueResult r = run_cue_experiment(p, kind, run);
    EXPECT_EQ(r.critic, kind);
    for (double v : r.at(CuePhase::Late, TrialType::Both).td_mean) EXPECT_TRUE(std::isfinite(v));
  }
  CueExperimentParams cascade({"cascade"});
  EXPECT_THROW(apply_setting(cascade, "tdlambda.alpha=0.1"), UsageError);
  apply_setting(cascade, "cascade.hidden_step=1e-4");
  EXPECT_THROW(CueExperimentParams({"tabular"}), UsageError);
  // Per step: a rule that needs a clock is refused with the section's key.
  try {
    CueExperimentParams q({"linear"});
    apply_setting(q, "linear.step_rule=dt-scaled");
    q.validate();
    ADD_FAILURE();
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("linear.step_rule: dt-scaled needs a control period", 0),
              0U)
        << e.what();
  }
}

// 0.2.0's name of the delay line's length reads as the task key it became.
TEST(cue_protocol, TapsIsTheTasksCscLength) {
  CueExperimentParams p;
  apply_setting(p, "tdlambda.taps=12");
  EXPECT_EQ(p.task.csc_taps, 12);
}

TEST(cue_protocol, AggregateGivesMeanAndStandardError) {
  ProbeTrace a{{1.0, 0.0}, {0.5, 0.0}};
  ProbeTrace b{{3.0, 0.0}, {1.5, 0.0}};
  const ProbeStats s = aggregate({&a, &b});
  EXPECT_DOUBLE_EQ(s.td_mean[0], 2.0);
  EXPECT_DOUBLE_EQ(s.td_sem[0], 1.0);  // sd = sqrt(2), / sqrt(2)
  EXPECT_DOUBLE_EQ(s.value_mean[0], 1.0);
  EXPECT_DOUBLE_EQ(s.td_sem[1], 0.0);
}

TEST(cue_protocol, RunValidationNamesTheFlag) {
  CueRun run;
  run.nets = 0;
  EXPECT_THROW(run.validate(), UsageError);
  run = CueRun{};
  run.late = run.early;
  try {
    run.validate();
    ADD_FAILURE();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--late"), std::string::npos);
  }
}

// A critic that blows up is stopped at the step where its value first stops being finite, and
// the message says where: net, trial and step.
TEST(cue_protocol, DivergenceNamesNetTrialAndStep) {
  CueExperimentParams p;
  apply_setting(p, "tdlambda.alpha=1e300");  // each update multiplies the weights by ~1e300
  CueRun run;
  run.nets = 1;
  run.early = 1;
  run.late = 3;
  try {
    run_cue_experiment(p, "tdlambda", run);
    ADD_FAILURE() << "no divergence detected";
  } catch (const RuntimeFailure& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("two-cue critic diverged at net 0, "), std::string::npos) << what;
    EXPECT_NE(what.find(", step "), std::string::npos) << what;
    EXPECT_TRUE(what.find(": value is ") != std::string::npos ||
                what.find(": TD signal is ") != std::string::npos ||
                what.find(": tdlambda critic: weights diverged") != std::string::npos)
        << what;
  }
}

}  // namespace
}  // namespace cac::tasks

// The input codes on the real stream: the paper code passes x(t) through, the CSC has exactly
// one active tap per started cue at its delay, microstimuli follow each cue's onset.
#include "cac/tasks/cues/cue_encoder.h"

#include <vector>

#include <gtest/gtest.h>

namespace cac::tasks {
namespace {

constexpr int kTaps = 26;

TEST(cue_encoder, PaperPassesTheChannelsThrough) {
  TwoCueParams p;
  TwoCueStream s(p);
  CueEncoder enc(InputCode::Paper, p, kTaps);
  ASSERT_EQ(enc.size(), kNumCueChannels);
  s.begin_trial(TrialType::Both);
  while (!s.trial_done()) {
    const CueObservation& o = s.next();
    const auto x = enc.encode(o);
    for (std::size_t c = 0; c < o.x.size(); ++c) EXPECT_EQ(x[c], o.x[c]);
  }
}

TEST(cue_encoder, CscHasOneActiveTapAtEachDelay) {
  TwoCueParams p;
  TwoCueStream s(p);
  CueEncoder enc(InputCode::Csc, p, kTaps);
  ASSERT_EQ(enc.size(), 2 * kTaps);
  s.begin_trial(TrialType::Both);
  const std::array<int, 2> onset = {p.cue1_step, p.cue2_step};
  for (int t = 0; t < s.period(); ++t) {
    const auto x = enc.encode(s.next());
    for (int line = 0; line < 2; ++line) {
      const int delay = t - onset[static_cast<std::size_t>(line)];
      for (int k = 0; k < kTaps; ++k) {
        const bool active = delay >= 0 && delay == k;
        EXPECT_EQ(x[static_cast<std::size_t>(line * kTaps + k)], active ? 1.0 : 0.0)
            << "step " << t << " line " << line << " tap " << k;
      }
    }
  }
}

TEST(cue_encoder, MicrostimuliFollowEachCueOnsetAcrossTrials) {
  TwoCueParams p;
  TwoCueStream s(p);
  CueEncoder enc(InputCode::Microstimulus, p, kTaps);
  const int m = p.microstimulus.count;
  ASSERT_EQ(enc.size(), 2 * m);
  std::vector<double> expect(static_cast<std::size_t>(m));
  // Trial 1 with both cues, trial 2 without cue 2: cue 2's trace keeps ageing through trial 2.
  const std::array<TrialType, 2> trials = {TrialType::Both, TrialType::Cue2Omitted};
  for (std::size_t n = 0; n < trials.size(); ++n) {
    s.begin_trial(trials[n]);
    for (int t = 0; t < s.period(); ++t) {
      const auto x = enc.encode(s.next());
      const int abs_t = static_cast<int>(n) * s.period() + t;
      // Last onsets: cue 1 at step cue1_step of every trial, cue 2 only in trial 1.
      const int cue1_last =
          t >= p.cue1_step ? abs_t - t + p.cue1_step : abs_t - t - s.period() + p.cue1_step;
      const std::array<int, 2> age = {cue1_last >= 0 ? abs_t - cue1_last : -1, abs_t - p.cue2_step};
      for (int line = 0; line < 2; ++line) {
        p.microstimulus.features(age[static_cast<std::size_t>(line)], expect);
        for (int i = 0; i < m; ++i) {
          EXPECT_DOUBLE_EQ(x[static_cast<std::size_t>(line * m + i)],
                           expect[static_cast<std::size_t>(i)]);
        }
      }
    }
  }
}

}  // namespace
}  // namespace cac::tasks

// The critic's input vector on the two-cue stream, in the chosen input code
// (tasks/cues/cue_code.h).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "cac/core/tapped_delay_line.h"
#include "cac/tasks/cues/cue_code.h"
#include "cac/tasks/cues/two_cue.h"

namespace cac::tasks {

// The stimuli the temporal codes represent: the two cues only (as Pan et al.'s CSC, the reward
// pulses stay out, so nothing but the cues' timing announces the reward).
inline constexpr std::array<Channel, 2> kTimedChannels = {Channel::Cue1, Channel::Cue2};

// Maps each observation of the stream to the critic's input vector:
//  - Paper: the four decaying channels x(t) as they are;
//  - Csc: one delay line of `csc_taps` binary features per cue, from its onset;
//  - Microstimulus: task.microstimulus.count features per cue, from its onset.
// A value type (copies share only an immutable table), so probes copy it with their learner.
class CueEncoder {
 public:
  CueEncoder(InputCode code, const TwoCueParams& task, int csc_taps);

  int size() const { return size_; }
  InputCode code() const { return code_; }
  // Advances one step with observation x(t); returns the input vector for it (valid until the
  // next call).
  std::span<const double> encode(const CueObservation& o);

 private:
  InputCode code_;
  int size_ = 0;
  std::optional<core::TappedDelayLine> csc_;
  // Microstimuli by age: row a holds a cue's features `a` steps after its onset.
  int count_ = 0;
  int table_ages_ = 0;
  MicrostimulusCode ms_;
  std::shared_ptr<const std::vector<double>> table_;
  std::array<int, kTimedChannels.size()> age_{};  // steps since each cue's onset; -1 = never
  std::vector<double> x_;
};

}  // namespace cac::tasks

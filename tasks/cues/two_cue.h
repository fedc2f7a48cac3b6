// Two-cue classical conditioning (Johard & Ruffaldi 2014, §IV-B; after Pan et al. 2005): the
// trial timeline as a data table of events, and the decaying four-channel stimulus stream.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "cac/base/enum_names.h"
#include "cac/base/rng.h"
#include "cac/tasks/cues/cue_code.h"

namespace cac::tasks {

// The four critic input channels, in observation order.
enum class Channel : int { Cue1 = 0, Cue2 = 1, PreReward = 2, PostReward = 3 };
inline constexpr int kNumCueChannels = 4;

// The three kinds of training trial of the paper (the two rewarded ones double as probes).
enum class TrialType : int { Both = 0, Cue2Omitted = 1, RewardOmitted = 2 };
inline constexpr int kNumTrialTypes = 3;

// Short names used in files and on the command line: "cue2", "nocue2", "noreward".
constexpr auto enum_names(TrialType) {
  return std::array{EnumName{TrialType::Both, "cue2"}, EnumName{TrialType::Cue2Omitted, "nocue2"},
                    EnumName{TrialType::RewardOmitted, "noreward"}};
}
constexpr std::string_view enum_noun(TrialType) { return "probe"; }

// What a trial type contains.
struct TrialSpec {
  bool cue2 = true;    // cue 2 is presented
  bool reward = true;  // the reward is delivered
};
TrialSpec trial_spec(TrialType t);

// Task parameters. Steps are 0-based indices within a trial (the paper: "a step is roughly 1 s").
struct TwoCueParams {
  int trial_steps = 40;  // [steps] length of the recorded trial window
  int cue1_step = 14;    // [step] cue 1 onset: 15 steps before the reward
  int cue2_step = 24;    // [step] cue 2 onset: 5 steps before the reward
  int reward_step = 29;  // [step] the reward r(29) arrives with observation x(29) ("after step 29")
  int gap_steps = 100;   // [steps] inter-trial interval after each trial (paper: 100)
  double decay = 0.98;   // [1/step] input retention per step, x <- decay*x (paper: "decay of 0.02")
  double reward = 1.0;   // [reward units] size of the delivered reward
  double p_both = 0.6;   // probability of a trial with both cues and reward
  double p_cue2_omitted = 0.2;    // probability of a trial without cue 2, rewarded
  double p_reward_omitted = 0.2;  // probability of a trial with both cues, no reward
  // The paper ties both reward pulses to a delivered reward (the literal reading, default).
  // true: the pre-reward pulse comes on every trial, a pure timing signal.
  bool pre_pulse_always = false;
  // What the critics see of the stream (tasks/cues/cue_encoder.h): the paper's decaying channels,
  // or a temporal code of the two cues. TD(lambda) keeps its delay line under `paper`
  // (tasks/cues/two_cue_experiment.h).
  InputCode input_code = InputCode::Paper;
  MicrostimulusCode microstimulus;  // parameters of InputCode::Microstimulus
  // [steps] length of each delay line of the csc code. 26 = from cue 1 (step 14) to the last
  // step of the 40-step trial, so every trial step after a cue has its own feature (cue 2's line
  // runs 10 steps into the gap).
  int csc_taps = 26;

  // Throws UsageError naming the first bad field.
  void validate() const;

  template <class V>
  void visit(V& v) {
    v("trial_steps", trial_steps, "length of the recorded trial [steps]");
    v("cue1_step", cue1_step, "cue 1 onset, 0-based step within the trial");
    v("cue2_step", cue2_step, "cue 2 onset, 0-based step within the trial");
    v("reward_step", reward_step,
      "reward step (0-based); the post-reward pulse shares it, the pre-reward pulse is one before");
    v("gap_steps", gap_steps, "inter-trial gap after each trial [steps]");
    v("decay", decay, "input retention per step, x <- decay*x [1/step]");
    v("reward", reward, "delivered reward [reward units]");
    v("p_both", p_both, "probability of a trial with both cues and reward");
    v("p_cue2_omitted", p_cue2_omitted, "probability of a rewarded trial without cue 2");
    v("p_reward_omitted", p_reward_omitted, "probability of a trial with both cues, no reward");
    v("pre_pulse_always", pre_pulse_always,
      "false: reward pulses only on rewarded trials (paper, literal); true: pre-reward pulse "
      "always");
    v("input_code", input_code,
      "critic input: paper (decaying channels) | csc (delay line per cue, csc_taps long) | "
      "microstimulus (Ludvig et al. 2008)");
    v.nested("microstimulus", microstimulus);
    v("csc_taps", csc_taps, "delay-line length per cue of the csc code [steps]");
  }
};

// What an event does: raise an input channel to 1, or deliver the reward.
enum class Signal : int { Cue1 = 0, Cue2 = 1, PreReward = 2, PostReward = 3, Reward = 4 };
// Names in timeline.json.
constexpr auto enum_names(Signal) {
  return std::array{EnumName{Signal::Cue1, "cue1"}, EnumName{Signal::Cue2, "cue2"},
                    EnumName{Signal::PreReward, "pre_reward_pulse"},
                    EnumName{Signal::PostReward, "post_reward_pulse"},
                    EnumName{Signal::Reward, "reward"}};
}
constexpr std::string_view enum_noun(Signal) { return "signal"; }

// When an event happens.
enum class Condition : int { Always, IfCue2, IfReward };
constexpr auto enum_names(Condition) {
  return std::array{EnumName{Condition::Always, "always"}, EnumName{Condition::IfCue2, "if_cue2"},
                    EnumName{Condition::IfReward, "if_reward"}};
}
constexpr std::string_view enum_noun(Condition) { return "condition"; }

struct Event {
  int step;             // 0-based step within the trial
  Signal signal;        // channel raised to 1, or the reward
  Condition condition;  // which trial types carry it
};

// The trial's events as data. Every channel value and reward of the stream comes from this table.
std::vector<Event> event_table(const TwoCueParams& p);

// Draws a training trial type with the configured probabilities.
TrialType sample_trial_type(const TwoCueParams& p, Rng& rng);

// One learner step of the task: the observation x(t) and the reward r(t) arriving with it.
struct CueObservation {
  std::array<double, kNumCueChannels> x{};    // decaying channel values, in Channel order
  std::array<bool, kNumCueChannels> onset{};  // channel raised to 1 at this step
  double reward = 0.0;                        // r(t) [reward units]
  int step = 0;  // 0-based step within trial + gap (>= trial_steps inside the gap)
};

// The continuing stimulus stream: trials and gaps back to back, the channels decaying throughout
// (traces of one trial persist faintly into the next). A plain value type: copy it to branch off
// a probe trial without touching the original.
class TwoCueStream {
 public:
  explicit TwoCueStream(const TwoCueParams& p);

  // Starts a trial of the given type at its step 0. The previous trial's gap must be complete.
  void begin_trial(TrialType type);
  // Advances one step: decays the channels, applies this step's events, returns x(t) and r(t).
  const CueObservation& next();

  // Steps in one trial plus its gap.
  int period() const { return params_.trial_steps + params_.gap_steps; }
  bool trial_done() const { return obs_.step + 1 >= period(); }
  const TwoCueParams& params() const { return params_; }

 private:
  TwoCueParams params_;
  std::vector<Event> events_;
  TrialSpec spec_{};
  CueObservation obs_{};
  bool started_ = false;
};

}  // namespace cac::tasks

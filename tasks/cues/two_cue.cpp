// Two-cue conditioning timeline: the event table, trial sampling and the decaying stimulus stream.
#include "cac/tasks/cues/two_cue.h"

#include <cmath>
#include <string>

#include "cac/base/error.h"
#include "cac/base/number.h"

namespace cac::tasks {

namespace {

// Probabilities are user input; allow rounding in "0.6,0.2,0.2" but not a real mismatch.
constexpr double kProbabilitySumTolerance = 1e-9;

bool holds(Condition c, const TrialSpec& spec) {
  switch (c) {
    case Condition::Always:
      return true;
    case Condition::IfCue2:
      return spec.cue2;
    case Condition::IfReward:
      return spec.reward;
  }
  return false;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw UsageError("task." + what);
}

}  // namespace

TrialSpec trial_spec(TrialType t) {
  switch (t) {
    case TrialType::Both:
      return {true, true};
    case TrialType::Cue2Omitted:
      return {false, true};
    case TrialType::RewardOmitted:
      return {true, false};
  }
  return {};
}

void TwoCueParams::validate() const {
  require(trial_steps >= 2, "trial_steps: must be >= 2, got " + std::to_string(trial_steps));
  require(gap_steps >= 0, "gap_steps: must be >= 0, got " + std::to_string(gap_steps));
  // The pre-reward pulse sits one step before the reward, so the reward cannot be at step 0.
  require(reward_step >= 1 && reward_step < trial_steps,
          "reward_step: must be in [1, trial_steps), got " + std::to_string(reward_step));
  require(cue1_step >= 0 && cue1_step < trial_steps,
          "cue1_step: must be in [0, trial_steps), got " + std::to_string(cue1_step));
  require(cue2_step >= 0 && cue2_step < trial_steps,
          "cue2_step: must be in [0, trial_steps), got " + std::to_string(cue2_step));
  require(decay >= 0.0 && decay <= 1.0, "decay: must be in [0, 1], got " + format_double(decay));
  require(std::isfinite(reward), "reward: must be finite");
  for (const auto& [name, p] :
       {std::pair{"p_both", p_both}, std::pair{"p_cue2_omitted", p_cue2_omitted},
        std::pair{"p_reward_omitted", p_reward_omitted}}) {
    require(p >= 0.0 && p <= 1.0,
            std::string(name) + ": must be in [0, 1], got " + format_double(p));
  }
  const double sum = p_both + p_cue2_omitted + p_reward_omitted;
  require(std::abs(sum - 1.0) <= kProbabilitySumTolerance,
          "p_*: trial-type probabilities must sum to 1, got " + format_double(sum));
  microstimulus.validate("task.microstimulus.");
  require(csc_taps >= 1, "csc_taps: must be >= 1, got " + std::to_string(csc_taps));
}

std::vector<Event> event_table(const TwoCueParams& p) {
  // The post-reward pulse shares the reward's step: r(29) arrives together with x(29), so V(29)
  // can only "know" the reward came if the pulse is part of x(29). One step later, the learned
  // prediction would show up as a negative delta(30) and the reward response would never shrink.
  const int pre_step = p.reward_step - 1;
  const int post_step = p.reward_step;
  return {
      {p.cue1_step, Signal::Cue1, Condition::Always},
      {p.cue2_step, Signal::Cue2, Condition::IfCue2},
      {pre_step, Signal::PreReward, p.pre_pulse_always ? Condition::Always : Condition::IfReward},
      {post_step, Signal::PostReward, Condition::IfReward},
      {p.reward_step, Signal::Reward, Condition::IfReward},
  };
}

TrialType sample_trial_type(const TwoCueParams& p, Rng& rng) {
  const double u = rng.uniform();
  if (u < p.p_both) return TrialType::Both;
  if (u < p.p_both + p.p_cue2_omitted) return TrialType::Cue2Omitted;
  return TrialType::RewardOmitted;
}

TwoCueStream::TwoCueStream(const TwoCueParams& p) : params_(p), events_(event_table(p)) {
  params_.validate();
  obs_.step = period() - 1;  // as if a gap had just ended: ready for begin_trial
}

void TwoCueStream::begin_trial(TrialType type) {
  if (started_ && !trial_done())
    throw RuntimeFailure("TwoCueStream: trial started before the gap ended");
  spec_ = trial_spec(type);
  obs_.step = -1;
  started_ = true;
}

const CueObservation& TwoCueStream::next() {
  if (!started_ || trial_done()) throw RuntimeFailure("TwoCueStream: next() outside a trial");
  ++obs_.step;
  for (double& v : obs_.x) v *= params_.decay;
  obs_.onset.fill(false);
  obs_.reward = 0.0;
  for (const Event& e : events_) {
    if (e.step != obs_.step || !holds(e.condition, spec_)) continue;
    if (e.signal == Signal::Reward) {
      obs_.reward += params_.reward;
    } else {
      const auto c = static_cast<std::size_t>(e.signal);
      obs_.x[c] = 1.0;
      obs_.onset[c] = true;
    }
  }
  return obs_;
}

}  // namespace cac::tasks

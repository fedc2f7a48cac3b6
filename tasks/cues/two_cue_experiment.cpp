// Figure 3 protocol: per-net training on the two-cue stream, probes on copies, per-step averages.
#include "tasks/cues/two_cue_experiment.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <span>
#include <string>
#include <utility>

#include "base/error.h"
#include "base/interrupt.h"
#include "base/number.h"
#include "base/rng.h"

namespace cac::tasks {

namespace {

// Seed-derivation tags: one stream of trial types and one of initial weights per net. Both
// critics of a net see the same trial sequence (a paired comparison).
const std::uint64_t kTrialStreamTag = hash_tag("two-cue/trials");
const std::uint64_t kCriticInitTag = hash_tag("two-cue/critic-init");

// Tuned cascade settings for this task; the reasons are at CueExperimentParams::default_cascade.
constexpr double kTunedHiddenStep = 5e-5;  // [per step]
constexpr double kReadoutBias = 1e-4;      // [1] value of the readout's constant input

// The code each critic reads: the cascade the chosen one; TD(lambda) its delay line under
// `paper` (a linear TD(lambda) on the paper's decaying traces has no sense of time; Pan et al.'s
// model is the CSC), else the chosen temporal code.
InputCode critic_code(CueCritic critic, InputCode chosen) {
  if (critic == CueCritic::TdLambda && chosen == InputCode::Paper) return InputCode::Csc;
  return chosen;
}

class CascadeLearner {
 public:
  CascadeLearner(const CueExperimentParams& p, Rng& rng)
      : code_(critic_code(CueCritic::Cascade, p.task.input_code), p.task, p.tdlambda.taps),
        critic_(p.cascade, code_.size(), rng) {}
  double step(const CueObservation& o) { return critic_.step(code_.encode(o), o.reward); }
  double value() const { return critic_.value(); }
  static double gamma(const CueExperimentParams& p) { return p.cascade.gamma; }

 private:
  CueEncoder code_;
  core::CascadeCritic critic_;
};

class TdLambdaLearner {
 public:
  explicit TdLambdaLearner(const CueExperimentParams& p)
      : code_(critic_code(CueCritic::TdLambda, p.task.input_code), p.task, p.tdlambda.taps),
        td_(p.tdlambda, code_.size()) {}
  double step(const CueObservation& o) { return td_.step(code_.encode(o), o.reward); }
  double value() const { return td_.value(); }
  static double gamma(const CueExperimentParams& p) { return p.tdlambda.gamma; }

 private:
  CueEncoder code_;
  core::TdLambdaCritic td_;
};

// A NaN or an infinity, caught at the step where it first appears and named with where.
[[noreturn]] void diverged(int net, const std::string& trial, int step, const std::string& what) {
  throw RuntimeFailure("two-cue critic diverged at net " + std::to_string(net) + ", " + trial +
                       ", step " + std::to_string(step) + ": " + what);
}

// One learning step, its divergence (a non-finite value, or the learner's own check of its
// weights) named with the net, the trial and the step.
template <class Learner>
double checked_step(Learner& learner, const CueObservation& o, int net, const std::string& trial,
                    int step) {
  double v = 0.0;
  try {
    v = learner.step(o);
  } catch (const RuntimeFailure& e) {
    diverged(net, trial, step, e.what());
  }
  if (!std::isfinite(v)) diverged(net, trial, step, "value is " + format_double(v));
  return v;
}

// One probe trial on copies of the learner and the stream: the originals are untouched.
template <class Learner>
ProbeTrace probe(const Learner& learner, const TwoCueStream& stream, TrialType type, double gamma,
                 int net, CuePhase phase) {
  Learner l = learner;
  TwoCueStream s = stream;
  s.begin_trial(type);
  const int n = s.params().trial_steps;
  ProbeTrace out;
  out.td.reserve(static_cast<std::size_t>(n));
  out.value.reserve(static_cast<std::size_t>(n));
  double v_prev = l.value();  // V(-1): the last step of the preceding gap
  const std::string where =
      std::string(enum_name(phase)) + " probe " + std::string(enum_name(type));
  for (int t = 0; t < n; ++t) {
    const CueObservation& o = s.next();
    const double v = checked_step(l, o, net, where, t);
    const double td = core::intrinsic_reward(gamma, /*reward_units=*/false, o.reward, v, v_prev);
    if (!std::isfinite(td)) diverged(net, where, t, "TD signal is " + format_double(td));
    out.td.push_back(td);
    out.value.push_back(v);
    v_prev = v;
  }
  return out;
}

template <class Learner>
NetProbes train_and_probe(Learner learner, const CueExperimentParams& p, const CueRun& run, int net,
                          bool probe_early) {
  Rng trials(derive_seed(run.seed, {static_cast<std::uint64_t>(net), kTrialStreamTag}));
  TwoCueStream stream(p.task);
  const double gamma = Learner::gamma(p);
  NetProbes out;
  auto probe_all = [&](CuePhase phase) {
    for (std::size_t k = 0; k < kProbeTypes.size(); ++k) {
      out[static_cast<std::size_t>(phase)][k] =
          probe(learner, stream, kProbeTypes[k], gamma, net, phase);
    }
  };
  for (int trial = 1; trial <= run.late; ++trial) {
    // A net is 400 trials: seconds in a -O0 sanitizer build, so poll per trial, not per net.
    throw_if_interrupted();
    stream.begin_trial(sample_trial_type(p.task, trials));
    const std::string where = "trial " + std::to_string(trial);
    for (int k = 0; k < stream.period(); ++k) checked_step(learner, stream.next(), net, where, k);
    if (trial == run.early && probe_early) probe_all(CuePhase::Early);
    if (trial == run.late) probe_all(CuePhase::Late);
  }
  return out;
}

}  // namespace

core::CascadeCriticParams CueExperimentParams::default_cascade() {
  core::CascadeCriticParams c;  // reference values (spec §2)
  c.hidden_step = kTunedHiddenStep;
  c.readout_bias = kReadoutBias;
  return c;
}

void CueExperimentParams::validate() const {
  task.validate();
  cascade.validate("cascade.");
  tdlambda.validate();
}

void CueRun::validate() const {
  if (nets < 1) throw UsageError("--nets: must be >= 1, got " + std::to_string(nets));
  if (nets > kMaxCueNets) {
    throw UsageError("--nets: " + std::to_string(nets) + " exceeds the limit of " +
                     std::to_string(kMaxCueNets));
  }
  if (early < 1) throw UsageError("--early: must be >= 1, got " + std::to_string(early));
  for (const auto& [flag, n] : {std::pair{"--early", early}, std::pair{"--late", late}}) {
    if (n > kMaxCueTrials) {
      throw UsageError(std::string(flag) + ": " + std::to_string(n) + " exceeds the limit of " +
                       std::to_string(kMaxCueTrials) + " trials");
    }
  }
  if (late <= early) {
    throw UsageError("--late: must be > --early (" + std::to_string(early) + "), got " +
                     std::to_string(late));
  }
}

const ProbeStats& CueResult::at(CuePhase ph, TrialType probe_type) const {
  for (std::size_t k = 0; k < kProbeTypes.size(); ++k) {
    if (kProbeTypes[k] == probe_type) return stats[static_cast<std::size_t>(ph)][k];
  }
  throw RuntimeFailure("CueResult: no such probe");
}

NetProbes run_cue_net(const CueExperimentParams& p, CueCritic critic, const CueRun& run, int net,
                      bool probe_early) {
  if (critic == CueCritic::Cascade) {
    Rng init(derive_seed(run.seed, {static_cast<std::uint64_t>(net), kCriticInitTag}));
    return train_and_probe(CascadeLearner(p, init), p, run, net, probe_early);
  }
  return train_and_probe(TdLambdaLearner(p), p, run, net, probe_early);
}

ProbeStats aggregate(const std::vector<const ProbeTrace*>& traces) {
  ProbeStats s;
  if (traces.empty()) return s;
  const std::size_t steps = traces.front()->td.size();
  const double n = static_cast<double>(traces.size());
  s.td_mean.assign(steps, 0.0);
  s.td_sem.assign(steps, 0.0);
  s.value_mean.assign(steps, 0.0);
  for (std::size_t t = 0; t < steps; ++t) {
    double sum = 0.0;
    double vsum = 0.0;
    for (const ProbeTrace* tr : traces) {
      sum += tr->td[t];
      vsum += tr->value[t];
    }
    const double mean = sum / n;
    double ss = 0.0;
    for (const ProbeTrace* tr : traces) ss += (tr->td[t] - mean) * (tr->td[t] - mean);
    s.td_mean[t] = mean;
    s.td_sem[t] = traces.size() > 1 ? std::sqrt(ss / (n - 1.0) / n) : 0.0;
    s.value_mean[t] = vsum / n;
  }
  return s;
}

CueResult run_cue_experiment(const CueExperimentParams& p, CueCritic critic, const CueRun& run,
                             const std::function<void(int)>& on_net) {
  p.validate();
  run.validate();
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  std::vector<NetProbes> nets;
  nets.reserve(static_cast<std::size_t>(run.nets));
  for (int i = 0; i < run.nets; ++i) {
    nets.push_back(run_cue_net(p, critic, run, i));
    if (on_net) on_net(i + 1);
  }
  CueResult r;
  r.critic = critic;
  r.nets = run.nets;
  for (std::size_t ph = 0; ph < kNumCuePhases; ++ph) {
    for (std::size_t k = 0; k < kProbeTypes.size(); ++k) {
      std::vector<const ProbeTrace*> traces;
      traces.reserve(nets.size());
      for (const NetProbes& np : nets) traces.push_back(&np[ph][k]);
      r.stats[ph][k] = aggregate(traces);
    }
  }
  r.cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace cac::tasks

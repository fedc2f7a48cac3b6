// Figure 3 protocol: per-net training on the two-cue stream, probes on copies, per-step averages.
#include "cac/tasks/cues/two_cue_experiment.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>
#include <span>
#include <string>
#include <utility>

#include "cac/base/error.h"
#include "cac/base/interrupt.h"
#include "cac/base/number.h"
#include "cac/base/params.h"
#include "cac/base/rng.h"
#include "cac/core/critic.h"
#include "cac/core/critics/cascade_params.h"
#include "cac/core/critics/registry.h"
#include "cac/core/critics/td_lambda_critic.h"

namespace cac::tasks {

namespace {

// Seed-derivation tags: one stream of trial types and one of initial weights per net. Every
// critic of a net sees the same trial sequence (a paired comparison).
const std::uint64_t kTrialStreamTag = hash_tag("two-cue/trials");
const std::uint64_t kCriticInitTag = hash_tag("two-cue/critic-init");

// The reference cascade (spec §2: 4 inputs, H = 7, output step 1e-3, init ±0.003, bias input
// 1e-4, gamma 0.98) with two tuned changes, measured in docs/results.md (Figure 3):
//  - hidden step 5e-5 instead of the reference 3e-6, which is too slow for "late cue-1 response
//    > predicted-reward response" within 400 trials (3e-5 only just gets there; 1e-4 and more
//    saturate the cue-1 response by trial 100; 1e-3 diverges);
//  - readout constant input 1e-4 (as the hidden units' bias input) instead of 1: with 1, the
//    readout's bias weight jumps by output_step * sum(gamma^k) = 0.05 at every reward (its
//    trace sees a constant 1), and that jump, not a prediction, dominates delta(29).
constexpr double kTunedHiddenStep = 5e-5;  // [per step]
constexpr double kReadoutBias = 1e-4;      // [1] value of the readout's constant input

// The code a critic reads: the chosen one, except that TD(lambda) keeps its delay line under
// `paper` (a linear TD(lambda) on the paper's decaying traces has no sense of time; Pan et
// al.'s model is the CSC).
InputCode critic_code(const Choice& critic, InputCode chosen) {
  if (critic.holds<core::TdLambdaParams>() && chosen == InputCode::Paper) return InputCode::Csc;
  return chosen;
}

// A critic on its input code. A value type: probes copy it (the code and a clone of the critic).
class CueLearner {
 public:
  CueLearner(const CueExperimentParams& p, const CueCriticSection& s, Rng& init)
      : code_(critic_code(s.critic, p.task.input_code), p.task, p.task.csc_taps),
        critic_(core::make_critic(s.critic, core::CriticSetup{code_.size(), s.gamma, 0.0}, init)) {}
  CueLearner(const CueLearner& other) : code_(other.code_), critic_(other.critic_->clone()) {}
  CueLearner& operator=(const CueLearner&) = delete;
  CueLearner(CueLearner&&) noexcept = default;
  CueLearner& operator=(CueLearner&&) noexcept = default;
  ~CueLearner() = default;

  double step(const CueObservation& o) { return critic_->step(code_.encode(o), o.reward); }
  double value() const { return critic_->value(); }
  double td(double reward, double v, double v_prev) const {
    return critic_->td_error(reward, v, v_prev);
  }

 private:
  CueEncoder code_;
  std::unique_ptr<core::Critic> critic_;
};

// A NaN or an infinity, caught at the step where it first appears and named with where.
[[noreturn]] void diverged(int net, const std::string& trial, int step, const std::string& what) {
  throw RuntimeFailure("two-cue critic diverged at net " + std::to_string(net) + ", " + trial +
                       ", step " + std::to_string(step) + ": " + what);
}

// One learning step, its divergence (a non-finite value, or the learner's own check of its
// weights) named with the net, the trial and the step.
double checked_step(CueLearner& learner, const CueObservation& o, int net, const std::string& trial,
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
ProbeTrace probe(const CueLearner& learner, const TwoCueStream& stream, TrialType type, int net,
                 CuePhase phase) {
  CueLearner l = learner;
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
    const double td = l.td(o.reward, v, v_prev);
    if (!std::isfinite(td)) diverged(net, where, t, "TD signal is " + format_double(td));
    out.td.push_back(td);
    out.value.push_back(v);
    v_prev = v;
  }
  return out;
}

NetProbes train_and_probe(CueLearner learner, const CueExperimentParams& p, const CueRun& run,
                          int net, bool probe_early) {
  Rng trials(derive_seed(run.seed, {static_cast<std::uint64_t>(net), kTrialStreamTag}));
  TwoCueStream stream(p.task);
  NetProbes out;
  auto probe_all = [&](CuePhase phase) {
    for (std::size_t k = 0; k < kProbeTypes.size(); ++k) {
      out[static_cast<std::size_t>(phase)][k] = probe(learner, stream, kProbeTypes[k], net, phase);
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

Rng init_rng(const CueRun& run, int net) {
  return Rng(derive_seed(run.seed, {static_cast<std::uint64_t>(net), kCriticInitTag}));
}

}  // namespace

std::vector<std::string> figure_critics() { return {"cascade", "tdlambda"}; }

CueCriticSection::CueCriticSection(std::string_view kind) : critic(core::critic_parts(), kind) {
  if (critic.holds<core::CascadeCriticParams>()) {
    auto& c = critic.as<core::CascadeCriticParams>();
    c.hidden_step = kTunedHiddenStep;
    c.readout_bias = kReadoutBias;
  }
}

CueExperimentParams::CueExperimentParams(const std::vector<std::string>& kinds) {
  const PartSpace& parts = core::critic_parts();
  for (const std::string& kind : kinds) {
    if (!parts.find(kind)) {
      throw UsageError("--critic: unknown critic '" + excerpt(kind) + "' (" + parts.choices("|") +
                       "|both)");
    }
    critics.emplace_back(kind, CueCriticSection(kind));
  }
}

const CueCriticSection& CueExperimentParams::section(std::string_view kind) const {
  for (const auto& [name, s] : critics) {
    if (name == kind) return s;
  }
  throw UsageError("two-cue experiment: no critic '" + excerpt(kind) + "' in this run");
}

void CueExperimentParams::validate() const {
  task.validate();
  for (const auto& [kind, s] : critics) {
    const std::string prefix = kind + ".";
    if (!(std::isfinite(s.gamma) && s.gamma > 0.0 && s.gamma < 1.0)) {
      throw UsageError(prefix + "gamma: must be in (0, 1), got " + format_double(s.gamma));
    }
    s.critic.params().validate(prefix);
    // What only building it checks (a rule that needs a clock): once, on a throwaway net.
    Rng rng(0);
    try {
      (void)CueLearner(*this, s, rng);
    } catch (const UsageError& e) {
      throw UsageError(prefix + e.what());
    }
  }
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

NetProbes run_cue_net(const CueExperimentParams& p, std::string_view kind, const CueRun& run,
                      int net, bool probe_early) {
  Rng init = init_rng(run, net);
  return train_and_probe(CueLearner(p, p.section(kind), init), p, run, net, probe_early);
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

CueResult run_cue_experiment(const CueExperimentParams& p, std::string_view kind, const CueRun& run,
                             const std::function<void(int)>& on_net) {
  p.validate();
  run.validate();
  (void)p.section(kind);
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  std::vector<NetProbes> nets;
  nets.reserve(static_cast<std::size_t>(run.nets));
  for (int i = 0; i < run.nets; ++i) {
    nets.push_back(run_cue_net(p, kind, run, i));
    if (on_net) on_net(i + 1);
  }
  CueResult r;
  r.critic = std::string(kind);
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

// The Figure 3 protocol: train many independently seeded critics on the two-cue stream, probe
// them after `early` and `late` trials on copies, and average the TD signal per trial step.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include "base/enum_names.h"
#include "core/cascade_critic.h"
#include "core/td_lambda.h"
#include "tasks/cues/cue_encoder.h"
#include "tasks/cues/two_cue.h"

namespace cac::tasks {

// The two critics of the figure: the cascade critic (the paper's) and the TD(lambda) baseline.
enum class CueCritic : int { Cascade = 0, TdLambda = 1 };
constexpr auto enum_names(CueCritic) {
  return std::array{EnumName{CueCritic::Cascade, "cascade"},
                    EnumName{CueCritic::TdLambda, "tdlambda"}};
}
constexpr std::string_view enum_noun(CueCritic) { return "critic"; }

// Everything that shapes the learners and the task (the --set keys). The run's size and seed
// are in CueRun.
struct CueExperimentParams {
  TwoCueParams task;
  core::CascadeCriticParams cascade = default_cascade();
  core::TdLambdaParams tdlambda;

  // The reference parameters (spec §2: 4 inputs, H = 7, output step 1e-3, init ±0.003, bias input
  // 1e-4, gamma 0.98) with two tuned changes, measured in docs/results.md (Figure 3):
  //  - hidden step 5e-5 instead of the reference 3e-6, which is too slow for "late cue-1 response
  //    > predicted-reward response" within 400 trials (3e-5 only just gets there; 1e-4 and more
  //    saturate the cue-1 response by trial 100; 1e-3 diverges);
  //  - readout constant input 1e-4 (as the hidden units' bias input) instead of 1: with 1, the
  //    readout's bias weight jumps by output_step * sum(gamma^k) = 0.05 at every reward (its
  //    trace sees a constant 1), and that jump, not a prediction, dominates delta(29).
  static core::CascadeCriticParams default_cascade();

  void validate() const;

  template <class V>
  void visit(V& v) {
    v.nested("task", task);
    v.nested("cascade", cascade);
    v.nested("tdlambda", tdlambda);
  }
};

// Critics one run averages at most (the paper's figure uses 100): each keeps its probe traces
// until the averages are taken.
inline constexpr int kMaxCueNets = 100000;
// Training trials before a probe at most: beyond it a run takes days.
inline constexpr int kMaxCueTrials = 1'000'000'000;

struct CueRun {
  int nets = 100;          // independently seeded critics averaged per step
  int early = 100;         // [trials] training before the early probes
  int late = 400;          // [trials] training before the late probes
  std::uint64_t seed = 1;  // root seed; net i's seeds derive from (seed, i) only
  // Throws UsageError naming --nets / --early / --late: below 1 (late: not above early) or
  // beyond kMaxCueNets / kMaxCueTrials.
  void validate() const;
};

enum class CuePhase : int { Early = 0, Late = 1 };
inline constexpr int kNumCuePhases = 2;
constexpr auto enum_names(CuePhase) {
  return std::array{EnumName{CuePhase::Early, "early"}, EnumName{CuePhase::Late, "late"}};
}
constexpr std::string_view enum_noun(CuePhase) { return "phase"; }
// The phases in output order.
inline constexpr std::array<CuePhase, kNumCuePhases> kCuePhases = {CuePhase::Early, CuePhase::Late};

// Probe trials, in output order: cue 2 given (rewarded), cue 2 omitted (rewarded), and the
// reward-omitted trial (not in the paper's figure; shows the omission dip).
inline constexpr std::array<TrialType, 3> kProbeTypes = {TrialType::Both, TrialType::Cue2Omitted,
                                                         TrialType::RewardOmitted};

// One probe trial of one net: delta(t) and V(t) for the trial's steps.
struct ProbeTrace {
  std::vector<double> td;
  std::vector<double> value;
};

// Across nets: mean and standard error of the mean per step.
struct ProbeStats {
  std::vector<double> td_mean, td_sem, value_mean;
  double td_at(int step) const { return td_mean.at(static_cast<std::size_t>(step)); }
  double sem_at(int step) const { return td_sem.at(static_cast<std::size_t>(step)); }
};

struct CueResult {
  CueCritic critic = CueCritic::Cascade;
  int nets = 0;
  // [phase][probe index in kProbeTypes]
  std::array<std::array<ProbeStats, kProbeTypes.size()>, kNumCuePhases> stats;
  double wall_s = 0.0;  // [s] wall time to train and probe all nets, single thread
  double cpu_s = 0.0;   // [s] processor time of the same (wall_s minus time lost to other jobs)
  const ProbeStats& at(CuePhase ph, TrialType probe) const;
};

// Probes of one net: [phase][probe].
using NetProbes = std::array<std::array<ProbeTrace, kProbeTypes.size()>, kNumCuePhases>;

// Trains net `net` (seeds from run.seed and net only) for run.late trials, probing on copies.
// probe_early = false skips the early probes (tests use it to show probes leave the learner alone).
NetProbes run_cue_net(const CueExperimentParams& p, CueCritic critic, const CueRun& run, int net,
                      bool probe_early = true);

// All nets of one critic, aggregated. `on_net(done)`, if set, is called after each net (progress).
CueResult run_cue_experiment(const CueExperimentParams& p, CueCritic critic, const CueRun& run,
                             const std::function<void(int)>& on_net = {});

// Mean and SEM (sample standard deviation / sqrt(n); 0 for n = 1) of each step over traces.
ProbeStats aggregate(const std::vector<const ProbeTrace*>& traces);

}  // namespace cac::tasks

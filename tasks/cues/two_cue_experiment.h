// The Figure 3 protocol: train many independently seeded critics on the two-cue stream, probe
// them after `early` and `late` trials on copies, and average the TD signal per trial step.
// Any registered critic (core/critics/registry.h) runs; the figure compares two of them.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cac/base/enum_names.h"
#include "cac/base/params_box.h"
#include "cac/tasks/cues/cue_encoder.h"
#include "cac/tasks/cues/two_cue.h"

namespace cac::tasks {

// The critics of the paper's figure (`--critic both`): its cascade and Pan et al.'s TD(lambda).
std::vector<std::string> figure_critics();

// One critic of the experiment: the task's discount for it and its own parameters (keys
// "<kind>.gamma", "<kind>.<its keys>"). Without a clock every parameter is per step.
struct CueCriticSection {
  explicit CueCriticSection(std::string_view kind);  // the kind's defaults for this task

  double gamma = 0.98;  // [per step] discount of its TD signal and traces
  Choice critic;        // of core/critics/registry.h

  template <class V>
  void visit(V& v) {
    v("gamma", gamma, "discount per step, in (0, 1) [1]");
    v.box(critic.params());
  }
};

// Everything that shapes the learners and the task (the --set keys). The run's size and seed
// are in CueRun.
struct CueExperimentParams {
  // The task and a section per critic of `kinds` (registered names; UsageError "--critic: ..."
  // for another).
  explicit CueExperimentParams(const std::vector<std::string>& kinds = figure_critics());

  TwoCueParams task;
  std::vector<std::pair<std::string, CueCriticSection>> critics;  // in run order

  const CueCriticSection& section(std::string_view kind) const;  // throws UsageError
  // Throws UsageError naming the first bad key ("cascade.hidden_step: ...").
  void validate() const;

  template <class V>
  void visit(V& v) {
    v.alias("tdlambda.taps", "task.csc_taps");  // its name before the csc code had its own key
    v.nested("task", task);
    for (auto& [kind, section] : critics) v.nested(kind, section);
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
  std::string critic;  // its registered kind
  int nets = 0;
  // [phase][probe index in kProbeTypes]
  std::array<std::array<ProbeStats, kProbeTypes.size()>, kNumCuePhases> stats;
  double wall_s = 0.0;  // [s] wall time to train and probe all nets, single thread
  double cpu_s = 0.0;   // [s] processor time of the same (wall_s minus time lost to other jobs)
  const ProbeStats& at(CuePhase ph, TrialType probe) const;
};

// Probes of one net: [phase][probe].
using NetProbes = std::array<std::array<ProbeTrace, kProbeTypes.size()>, kNumCuePhases>;

// Trains net `net` of critic `kind` (seeds from run.seed and net only) for run.late trials,
// probing on copies. probe_early = false skips the early probes (tests use it to show probes
// leave the learner alone).
NetProbes run_cue_net(const CueExperimentParams& p, std::string_view kind, const CueRun& run,
                      int net, bool probe_early = true);

// All nets of one critic, aggregated. `on_net(done)`, if set, is called after each net (progress).
CueResult run_cue_experiment(const CueExperimentParams& p, std::string_view kind, const CueRun& run,
                             const std::function<void(int)>& on_net = {});

// Mean and SEM (sample standard deviation / sqrt(n); 0 for n = 1) of each step over traces.
ProbeStats aggregate(const std::vector<const ProbeTrace*>& traces);

}  // namespace cac::tasks

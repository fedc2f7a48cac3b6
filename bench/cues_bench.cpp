// Time of one two-cue net (400 training trials of 140 steps, plus six probe trials), per critic:
// the unit of work `cac cues` repeats 100 times per critic, for each input code (task.input_code).
#include <benchmark/benchmark.h>

#include "cac/tasks/cues/two_cue_experiment.h"

namespace {

// `critic`: a registered critic's name (core/critics/registry.h).
void BM_CueNet(benchmark::State& state, const char* critic, cac::tasks::InputCode code) {
  cac::tasks::CueExperimentParams params;
  params.task.input_code = code;
  const cac::tasks::CueRun run;  // early 100, late 400
  int net = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(cac::tasks::run_cue_net(params, critic, run, net++));
  const int steps_per_trial = params.task.trial_steps + params.task.gap_steps;
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * run.late * steps_per_trial,
                         benchmark::Counter::kIsRate);
}

using cac::tasks::InputCode;
BENCHMARK_CAPTURE(BM_CueNet, cascade, "cascade", InputCode::Paper)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CueNet, tdlambda, "tdlambda", InputCode::Paper)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CueNet, cascade_csc, "cascade", InputCode::Csc)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CueNet, cascade_microstimulus, "cascade", InputCode::Microstimulus)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CueNet, tdlambda_microstimulus, "tdlambda", InputCode::Microstimulus)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

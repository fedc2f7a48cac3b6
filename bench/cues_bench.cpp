// Time of one two-cue net (400 training trials of 140 steps, plus six probe trials), per critic:
// the unit of work `cac cues` repeats 100 times per critic, for each input code (task.input_code).
#include <benchmark/benchmark.h>

#include "tasks/cues/two_cue_experiment.h"

namespace {

void BM_CueNet(benchmark::State& state, cac::tasks::CueCritic critic, cac::tasks::InputCode code) {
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

using cac::tasks::CueCritic;
using cac::tasks::InputCode;
BENCHMARK_CAPTURE(BM_CueNet, cascade, CueCritic::Cascade, InputCode::Paper)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CueNet, tdlambda, CueCritic::TdLambda, InputCode::Paper)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CueNet, cascade_csc, CueCritic::Cascade, InputCode::Csc)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CueNet, cascade_microstimulus, CueCritic::Cascade, InputCode::Microstimulus)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CueNet, tdlambda_microstimulus, CueCritic::TdLambda, InputCode::Microstimulus)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

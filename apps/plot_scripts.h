// Every gnuplot script of the suite, in one place: the learning curve of `cac train`, Figure 2
// of `cac sweep` and Figure 3 (and the omission panel) of `cac cues`, each drawn by run_gnuplot
// (apps/gnuplot.h). Input text (preset names, titles) enters a script only through
// gnuplot_text, data only as inline datablocks: no script names a path.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cac/tasks/cues/two_cue_experiment.h"
#include "cac/tasks/sweep/sweep_plan.h"

namespace cac::app {

// Balance time and return per epoch from `csv` (the text of epochs.csv: epoch, steps,
// balanced_s, outcome, return), with the success line at success_s. `epochs` is the number of
// epochs it holds.
std::string learning_curve_script(const std::string& csv, const std::string& title,
                                  double success_s, int epochs);

// The swing-up value map from `csv` (the text of value_map.csv: theta, theta_dot, value,
// action; theta fastest): V and the greedy action as two colour maps over (theta [deg],
// theta_dot [rad/s]).
std::string value_map_script(const std::string& csv, const std::string& title);

// Figure 2 for `plan` and its (possibly partial) results: median epochs to success against dt
// per algorithm, a p10-p90 band and the success count at each point.
std::string fig2_script(const tasks::SweepPlan& plan, const tasks::SweepResults& results);

// Draws fig2_script into `png`. Returns an empty string on success, otherwise the reason
// (e.g. gnuplot missing): the figure is optional, the CSV files are the result.
std::string plot_fig2(const tasks::SweepPlan& plan, const tasks::SweepResults& results,
                      const std::filesystem::path& png);

// The two-cue panels: rows = phases, columns = `probes`. Every panel shows all critics, the
// SEM as a band, and the cue and reward times as vertical lines.
struct CuePlot {
  std::vector<tasks::TrialType> probes;
  std::string title;
  int width = 0;   // [px]
  int height = 0;  // [px]
};
std::string cues_script(const std::vector<tasks::CueResult>& results,
                        const tasks::TwoCueParams& task, const tasks::CueRun& run,
                        const CuePlot& plot);

}  // namespace cac::app

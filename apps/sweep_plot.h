// Figure 2 of the sweep: median epochs to success against dt per algorithm, with a p10-p90
// band and the success count at each point, drawn by gnuplot (pngcairo).
#pragma once

#include <filesystem>
#include <string>

#include "tasks/sweep.h"

namespace cac::app {

// The gnuplot script for `plan` and its (possibly partial) results; the output path is the
// placeholder @OUTPUT@ of run_gnuplot.
std::string fig2_script(const tasks::SweepPlan& plan, const tasks::SweepResults& results);

// Draws fig2_script into `png`. Returns an empty string on success, otherwise the reason
// (e.g. gnuplot missing): the figure is optional, the CSV files are the result.
std::string plot_fig2(const tasks::SweepPlan& plan, const tasks::SweepResults& results,
                      const std::filesystem::path& png);

}  // namespace cac::app

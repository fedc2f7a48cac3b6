// Writes the Figure 2 gnuplot script: one datablock per algorithm (dt, median, p10, p90,
// "successes/trials"), drawn as a transparent band, a line and labels on log-log axes.
#include "apps/sweep_plot.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <vector>

#include "apps/gnuplot.h"

namespace cac::app {

namespace {

// Colour-blind-safe (Okabe-Ito) line colours, cycled over the algorithms.
constexpr std::array<const char*, 6> kColors{"#0072B2", "#D55E00", "#009E73",
                                             "#CC79A7", "#E69F00", "#56B4E9"};
constexpr int kWidthPx = 900;
constexpr int kHeightPx = 600;
// The x range extends this factor beyond the outermost dt so edge points and labels show.
constexpr double kXMargin = 1.4;
// Labels of successive algorithms sit above/below their points in steps of this many
// character heights, so algorithms at the same point stay readable.
constexpr double kLabelOffsetChars = 1.1;
// Cells without a success have no median: their count is shown at this height (graph units).
constexpr double kNoSuccessLabelY = 0.04;
constexpr double kNoSuccessLabelStep = 0.04;
constexpr double kBandOpacity = 0.18;

std::string num(double v) { return tasks::format_double(v); }

}  // namespace

std::string fig2_script(const tasks::SweepPlan& plan, const tasks::SweepResults& results) {
  const auto cells = tasks::summarize_cells(plan, results);
  const double dt_min = *std::min_element(plan.dts.begin(), plan.dts.end());
  const double dt_max = *std::max_element(plan.dts.begin(), plan.dts.end());
  std::string s;
  s += "set terminal pngcairo size " + std::to_string(kWidthPx) + "," + std::to_string(kHeightPx) +
       " noenhanced font 'Sans,11'\n";
  s += "set output @OUTPUT@\n";
  // Double quotes: gnuplot expands \n only there.
  s += "set title \"Epochs to success against time step (median; band p10-p90; labels "
       "successes/trials)\\n" +
       std::to_string(plan.trials) + " trials per point, at most " +
       std::to_string(plan.max_epochs) + " epochs, seed " + std::to_string(plan.seed) + "\"\n";
  s += "set xlabel 'time step dt [s]'\nset ylabel 'epochs to success'\n";
  s += "set logscale xy\nset grid\nset key top right\n";
  s += "set xrange [" + num(dt_min / kXMargin) + ":" + num(dt_max * kXMargin) + "]\n";
  std::string tics;
  for (double dt : plan.dts) {
    tics += (tics.empty() ? "" : ", ") + std::string("'") + num(dt) + "' " + num(dt);
  }
  s += "set xtics (" + tics + ")\n";
  s += "set style fill transparent solid " + num(kBandOpacity) + " noborder\n";

  // Lines join points in increasing dt, whatever the order of --dts.
  std::vector<std::size_t> by_dt(plan.dts.size());
  std::iota(by_dt.begin(), by_dt.end(), std::size_t{0});
  std::sort(by_dt.begin(), by_dt.end(),
            [&](std::size_t i, std::size_t j) { return plan.dts[i] < plan.dts[j]; });

  std::string plots;
  bool any_point = false;
  for (std::size_t a = 0; a < plan.algos.size(); ++a) {
    const std::string color = kColors[a % kColors.size()];
    const std::string block = "$algo" + std::to_string(a);
    std::string rows;
    for (std::size_t d : by_dt) {
      const auto& c = cells[a * plan.dts.size() + d];
      const std::string count = std::to_string(c.successes) + "/" + std::to_string(c.trials);
      if (c.median_epochs) {
        rows += num(plan.dts[d]) + " " + num(*c.median_epochs) + " " + num(*c.p10_epochs) + " " +
                num(*c.p90_epochs) + " \"" + count + "\"\n";
      } else if (c.trials > 0) {
        const double y = kNoSuccessLabelY + kNoSuccessLabelStep * static_cast<double>(a);
        s += "set label '" + plan.algos[a] + " " + count + "' at first " + num(plan.dts[d]);
        s += ", graph " + num(y) + " center textcolor rgb '" + color + "'\n";
      }
    }
    if (rows.empty()) continue;
    any_point = true;
    s += block;
    s += " << EOD\n";
    s += rows;
    s += "EOD\n";
    // Alternate above/below, moving further out every two algorithms: +1, -1, +2, -2, ...
    const double side = a % 2 == 0 ? 1.0 : -1.0;
    const std::size_t ring = a / 2 + 1;
    const double offset = side * kLabelOffsetChars * static_cast<double>(ring);
    if (!plots.empty()) plots += ", \\\n     ";
    const std::string rgb = " lc rgb '" + color + "'";
    plots += block;
    plots += " using 1:3:4 with filledcurves" + rgb + " notitle, \\\n     ";
    plots += block;
    plots +=
        " using 1:2 with linespoints lw 2 pt 7" + rgb + " title '" + plan.algos[a] + "', \\\n     ";
    plots += block;
    plots += " using 1:2:5 with labels offset 0," + num(offset) + " textcolor rgb '" + color +
             "' notitle";
  }
  if (!any_point) {
    // Nothing succeeded yet: draw the empty axes (with the 0/n labels) rather than fail.
    s += "set yrange [1:10]\n";
    plots = "1/0 notitle";
  }
  s += "plot " + plots + "\n";
  return s;
}

std::string plot_fig2(const tasks::SweepPlan& plan, const tasks::SweepResults& results,
                      const std::filesystem::path& png) {
  return run_gnuplot(fig2_script(plan, results), png);
}

}  // namespace cac::app

// The gnuplot scripts of train and sweep: the training learning curve and value map; Figure 2,
// one datablock per algorithm (dodged dt, median, p10, p90) drawn as error-bar lines above a
// strip of success counts, or for one dt a dot-and-interval chart. (Figure 3: plot_cues.cpp.)
#include "cac/apps/plot_scripts.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <set>
#include <sstream>
#include <vector>

#include "cac/apps/gnuplot.h"
#include "cac/base/number.h"
#include "cac/tasks/sweep/sweep_report.h"
#include "cac/tasks/sweep/sweep_stats.h"

namespace cac::app {

namespace {

// ---- Figure 2 ----

// Colour-blind-safe (Okabe-Ito) line colours, then two dark ones: eight presets, all distinct.
constexpr std::array<const char*, 8> kColors{"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                             "#E69F00", "#56B4E9", "#000000", "#8C564B"};
// Filled point types cycled with the colours (so algorithms stay apart in grey print too);
// each one's open version is the type before it.
constexpr std::array<int, 8> kPointTypes{7, 5, 9, 11, 13, 15, 7, 5};
constexpr int kWidthPx = 1000;
constexpr int kMainHeightPx = 560;
// The success strip below the plot: one text row per algorithm, so labels never overlap.
constexpr int kStripRowPx = 22;
constexpr int kStripPadPx = 60;  // its x axis label and tics
// The x range extends this factor beyond the outermost dt so edge points and labels show.
constexpr double kXMargin = 1.4;
// Points of one dt are spread over this fraction of the smallest gap between dts (log scale),
// at most kMaxDodge (natural-log units) between neighbouring algorithms.
constexpr double kDodgeSpread = 0.45;
constexpr double kMaxDodge = 0.07;
// Plot area in screen fractions: room on the right for the key (eight names).
constexpr double kLeftMargin = 0.09;
constexpr double kRightMargin = 0.80;
constexpr double kCharPx = 7.5;  // width of a character of Sans 11 (pngcairo), about
// One-dt chart: the cap line sits under a top margin of this factor.
constexpr double kCapHeadroom = 2.5;
constexpr double kBeyondArrow = 1.9;  // length of the "beyond the cap" arrow, as a factor

std::string num(double v) { return format_double(v); }
std::string color(std::size_t a) { return kColors[a % kColors.size()]; }
std::string point_type(std::size_t a) {
  return std::to_string(kPointTypes[a % kPointTypes.size()]);
}

// The dt tics, labelled or (for the plot above the strip) blank: grid lines only.
std::string tics_of(const tasks::SweepPlan& plan, bool labelled) {
  std::string tics;
  for (double dt : plan.dts) {
    tics +=
        (tics.empty() ? "" : ", ") + std::string("'") + (labelled ? num(dt) : "") + "' " + num(dt);
  }
  return tics;
}

// Left margin (screen fraction) wide enough for the longest algorithm name as a y tic label (as
// gnuplot_text shows it, without its quotes), and never more than half the figure.
double left_margin(const tasks::SweepPlan& plan) {
  constexpr double kMaxLeftMargin = 0.5;
  std::size_t longest = 0;
  for (const auto& a : plan.algos) longest = std::max(longest, gnuplot_text(a).size() - 2);
  return std::clamp(kCharPx * static_cast<double>(longest + 2) / kWidthPx, kLeftMargin,
                    kMaxLeftMargin);
}

// Horizontal offset factor of algorithm `a` of `n` at the plan's dts (1 for a lone algorithm).
double dodge_factor(const tasks::SweepPlan& plan, std::size_t a, std::size_t n) {
  if (n < 2) return 1.0;
  std::vector<double> logs;
  for (double dt : plan.dts) logs.push_back(std::log(dt));
  std::sort(logs.begin(), logs.end());
  double gap = kMaxDodge * static_cast<double>(n - 1) / kDodgeSpread;  // one dt: no constraint
  for (std::size_t i = 1; i < logs.size(); ++i) gap = std::min(gap, logs[i] - logs[i - 1]);
  const double step = std::min(kMaxDodge, kDodgeSpread * gap / static_cast<double>(n - 1));
  return std::exp(step * (static_cast<double>(a) - 0.5 * static_cast<double>(n - 1)));
}

// Figure 2 over several dts: the plot (median and p10-p90 bar per algorithm, dodged) above a
// strip of success counts, one row per algorithm.
std::string fig2_lines(const tasks::SweepPlan& plan, const tasks::SweepResults& results) {
  const auto cells = tasks::summarize_cells(plan, results);
  const std::size_t n_algos = plan.algos.size();
  const int strip_px = kStripPadPx + kStripRowPx * static_cast<int>(n_algos);
  const int height = kMainHeightPx + strip_px;
  const double strip_top = static_cast<double>(strip_px) / height;
  const double dt_min = *std::min_element(plan.dts.begin(), plan.dts.end());
  const double dt_max = *std::max_element(plan.dts.begin(), plan.dts.end());
  std::vector<std::size_t> by_dt(plan.dts.size());
  std::iota(by_dt.begin(), by_dt.end(), std::size_t{0});
  std::sort(by_dt.begin(), by_dt.end(),
            [&](std::size_t i, std::size_t j) { return plan.dts[i] < plan.dts[j]; });

  std::string s;
  s += "set terminal pngcairo size " + std::to_string(kWidthPx) + "," + std::to_string(height) +
       " noenhanced font 'Sans,11'\n";
  s += "set output\n";
  std::string plots;
  for (std::size_t a = 0; a < n_algos; ++a) {
    std::string rows;
    const double f = dodge_factor(plan, a, n_algos);
    for (std::size_t d : by_dt) {
      const auto& c = cells[plan.cell_index(a, d)];
      if (!c.median_epochs) continue;
      rows += num(plan.dts[d] * f) + " " + num(*c.median_epochs) + " " + num(*c.p10_epochs) + " " +
              num(*c.p90_epochs) + "\n";
    }
    if (rows.empty()) continue;
    const std::string block = "$algo" + std::to_string(a);
    s += block;
    s += " << EOD\n";
    s += rows;
    s += "EOD\n";
    if (!plots.empty()) plots += ", \\\n     ";
    plots += block + " using 1:2:3:4 with yerrorlines lw 2 pt " + point_type(a) +
             " ps 1.1 lc rgb '" + color(a) + "' title " + gnuplot_text(plan.algos[a]);
  }
  // Double quotes: gnuplot expands \n only there.
  s += "set multiplot title \"Epochs to success against time step: median over successful "
       "trials, bar p10-p90";
  s += n_algos > 1 ? " (points spread sideways per algorithm)" : "";
  s += "\\n" + std::to_string(plan.trials) + " trials per point, at most " +
       std::to_string(plan.max_epochs) + " epochs, seed " + std::to_string(plan.seed) +
       "; below: successes/trials\"\n";
  s += "set lmargin at screen " + num(left_margin(plan)) + "\nset rmargin at screen " +
       num(kRightMargin) + "\n";
  s += "set logscale x\nset xrange [" + num(dt_min / kXMargin) + ":" + num(dt_max * kXMargin) +
       "]\n";
  s += "set xtics (" + tics_of(plan, false) + ")\n";
  // The plot.
  s += "set tmargin at screen 0.90\nset bmargin at screen " + num(strip_top + 0.01) + "\n";
  s += "set logscale y\nset grid\nset ylabel 'epochs to success'\n";
  s += "set key outside right top\n";
  if (plots.empty()) {
    s += "set yrange [1:10]\n";
    plots = "1/0 notitle";
  }
  s += "plot " + plots + "\n";
  // The strip: successes/trials of every cell, algorithms top to bottom.
  s += "unset logscale y\nunset grid\nunset key\nset xtics (" + tics_of(plan, true) + ")\n";
  s += "set tmargin at screen " + num(strip_top) + "\nset bmargin at screen " +
       num(static_cast<double>(kStripPadPx - 10) / height) + "\n";
  s += "set xlabel 'time step dt [s]'\nset ylabel ''\nset yrange [" +
       num(static_cast<double>(n_algos) - 0.5) + ":-0.5]\n";
  std::string ytics;
  for (std::size_t a = 0; a < n_algos; ++a) {
    ytics += (a == 0 ? "" : ", ") + gnuplot_text(plan.algos[a]) + " " + std::to_string(a);
  }
  s += "set ytics (" + ytics + ") scale 0\n";
  for (std::size_t a = 0; a < n_algos; ++a) {
    for (std::size_t d = 0; d < plan.dts.size(); ++d) {
      const auto& c = cells[plan.cell_index(a, d)];
      s += "set label '" + std::to_string(c.successes) + "/" + std::to_string(c.trials) +
           "' at first " + num(plan.dts[d]) + ", first " + std::to_string(a) +
           " center textcolor rgb '" + color(a) + "'\n";
    }
  }
  s += "plot 1/0 notitle\nunset multiplot\n";
  return s;
}

// A one-dt sweep: per algorithm, the median epochs over all trials with its bootstrap 95%
// interval (a failure beyond the cap), the cap as a dashed line, successes/trials below.
std::string fig2_dots(const tasks::SweepPlan& plan, const tasks::SweepResults& results) {
  const auto cells = tasks::labelled_cells(plan, results);
  const double cap = plan.max_epochs;
  const std::size_t n_algos = plan.algos.size();
  std::string s;
  s += "set terminal pngcairo size " + std::to_string(kWidthPx) + "," +
       std::to_string(kMainHeightPx) + " noenhanced font 'Sans,11'\n";
  s += "set output\n";
  s += "set title \"Epochs to success at dt " + num(plan.dts.front()) +
       " s: median over all trials (a failure counts as beyond the cap), bar its bootstrap "
       "95% interval\\n" +
       std::to_string(plan.trials) + " trials per algorithm, at most " +
       std::to_string(plan.max_epochs) + " epochs (dashed), seed " + std::to_string(plan.seed) +
       "; open marker: median beyond the cap, arrow: interval beyond it\"\n";
  s += "set logscale y\nset grid ytics\nset ylabel 'epochs to success'\nunset key\n";
  s += "set xrange [-0.6:" + num(static_cast<double>(n_algos) - 0.4) + "]\n";
  s += "set yrange [*:" + num(cap * kCapHeadroom) + "]\n";
  std::string tics;
  for (std::size_t a = 0; a < n_algos; ++a) {
    tics += (a == 0 ? "" : ", ") + gnuplot_text(plan.algos[a]) + " " + std::to_string(a);
  }
  s += "set xtics (" + tics + ")" + (n_algos > 4 ? " rotate by -25" : "") + "\n";
  s += "set arrow from graph 0, first " + num(cap) + " to graph 1, first " + num(cap) +
       " nohead dt 2 lc rgb '#666666'\n";
  std::string plots;
  for (std::size_t a = 0; a < n_algos; ++a) {
    const auto& c = cells[a];
    const std::string count =
        c.stats ? std::to_string(c.stats->successes) + "/" + std::to_string(c.stats->trials)
                : "0/0";
    s += "set label '" + count + "' at first " + std::to_string(a) +
         ", graph 0.04 center textcolor rgb '" + color(a) + "'\n";
    if (!c.stats) continue;
    const auto clip = [cap](double v) { return std::min(v, cap); };
    const tasks::Bootstrap& m = c.stats->median_epochs;
    const bool beyond = std::isinf(m.value);
    const std::string block = "$dot" + std::to_string(a);
    s += block + " << EOD\n" + std::to_string(a) + " " + num(clip(m.value)) + " " +
         num(clip(m.interval.lo)) + " " + num(clip(m.interval.hi)) + "\nEOD\n";
    if (std::isinf(m.interval.hi)) {
      // The interval reaches beyond the cap: an arrow up from it says "and further".
      s += "set arrow from first " + std::to_string(a) + ", first " + num(cap) + " to first " +
           std::to_string(a) + ", first " + num(cap * kBeyondArrow) +
           " head size screen 0.01,30 lw 2 lc rgb '" + color(a) + "'\n";
    }
    if (!plots.empty()) plots += ", \\\n     ";
    // Filled marker for a median that is a number, open (type - 1) for one beyond the cap.
    const int pt = kPointTypes[a % kPointTypes.size()] - (beyond ? 1 : 0);
    plots += block + " using 1:2:3:4 with yerrorbars lw 2 pt " + std::to_string(pt) +
             " ps 1.6 lc rgb '" + color(a) + "'";
  }
  if (plots.empty()) plots = "1/0 notitle";
  s += "plot " + plots + "\n";
  return s;
}

// Columns of epochs.csv: epoch, steps, balanced_s, outcome, return (0-based index 4).
constexpr std::size_t kReturnColumn = 4;

// Whether epochs.csv's return tells more than the outcome: on the balancing task it is only
// 0 or -1 (the failure signal), a second axis of dots that repeats the balance time.
bool return_is_informative(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::set<std::string> values;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const auto cells = split(line, ',');
    if (cells.size() > kReturnColumn) values.emplace(cells[kReturnColumn]);
    if (values.size() > 2) return true;
  }
  return false;
}

}  // namespace

std::string learning_curve_script(const std::string& csv, const std::string& title,
                                  double success_s, int epochs) {
  const bool with_return = return_is_informative(csv);
  std::ostringstream os;
  os << "set terminal pngcairo size 900,500 noenhanced font 'sans,10'\n"
     << "set output\n"
     << gnuplot_datablock("epochs", csv) << "set datafile separator ','\n"
     << "set key top left autotitle columnhead\n"
     << "set xlabel 'epoch'\nset ylabel 'balanced [s]'\n";
  if (with_return) os << "set y2label 'return (summed reward)'\nset y2tics\nset ytics nomirror\n";
  os << "set yrange [0:" << success_s * 1.1 << "]\n"
     << "set title " << gnuplot_text(title) << "\n";
  if (epochs > 1) os << "set xrange [1:" << epochs << "]\n";
  if (epochs > 200) os << "set logscale x\n";
  os << "plot $epochs using 1:3 with linespoints pt 7 ps 0.4 title 'balance time', " << success_s
     << " with lines dt 2 title 'success'";
  if (with_return) os << ", $epochs using 1:5 axes x1y2 with points pt 6 ps 0.4 title 'return'";
  os << "\n";
  return os.str();
}

std::string value_map_script(const std::string& csv, const std::string& title) {
  std::ostringstream os;
  os << "set terminal pngcairo size 1200,500 noenhanced font 'sans,10'\n"
     << "set output\n"
     << gnuplot_datablock("map", csv) << "set datafile separator ','\n"
     << "set multiplot layout 1,2 title " << gnuplot_text(title) << "\n"
     << "set xlabel 'theta [deg] (0 = upright)'\nset ylabel 'theta dot [rad/s]'\n"
     << "set xrange [-180:180]\nset autoscale yfix\nset xtics 90\nset view map\n"
     << "set palette rgb 33,13,10\n";
  // The grid is a regular lattice (theta fastest): drawn as an image, every cell filled, where
  // squares at the points left white rows between them.
  const auto plot = [&](int column, const char* what) {
    os << "set title '" << what << "'\nplot $map using ($1*180/pi):2:" << column
       << " every ::1 with image notitle\n";
  };
  plot(3, "critic value V");
  plot(4, "actor: greedy action");
  os << "unset multiplot\n";
  return os.str();
}

std::string fig2_script(const tasks::SweepPlan& plan, const tasks::SweepResults& results) {
  return plan.dts.size() == 1 ? fig2_dots(plan, results) : fig2_lines(plan, results);
}

std::string plot_fig2(const tasks::SweepPlan& plan, const tasks::SweepResults& results,
                      const std::filesystem::path& png) {
  return run_gnuplot(fig2_script(plan, results), png);
}

}  // namespace cac::app

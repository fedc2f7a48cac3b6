// The Figure 3 panels of `cac cues` (and its omission panel): the TD signal per step of every
// critic, the SEM as a band, the cue and reward times as vertical lines. Its text is the
// suite's own (no input text reaches it), drawn with enhanced text for the Greek letters.
#include <algorithm>
#include <array>
#include <cctype>
#include <sstream>
#include <string>
#include <vector>

#include "cac/apps/plot_scripts.h"
#include "cac/base/enum_names.h"
#include "cac/base/number.h"

namespace cac::app {

namespace {

// Nine significant digits: the cue CSVs' precision, plenty for a plot.
constexpr int kCueDigits = 9;

std::string fmt(double v) { return format_significant(v, kCueDigits); }

struct CriticStyle {
  std::string color;
  std::string label;
};
// The figure's two critics as the paper draws them (TD(lambda) reads the delay line under
// `paper` and `csc`, microstimuli under `microstimulus`); any other registered critic in a
// colour of its own, labelled with its name.
CriticStyle style(const std::string& critic, tasks::InputCode code, std::size_t index) {
  const std::vector<std::string> figure = tasks::figure_critics();
  if (critic == figure.front()) return {"#1f5fb4", "cascade critic"};
  if (critic == figure.back()) {
    return {"#d2561e", code == tasks::InputCode::Microstimulus ? "TD({/Symbol l}), microstimuli"
                                                               : "TD({/Symbol l}), delay line"};
  }
  constexpr std::array<const char*, 4> kPalette = {"#2a9d2a", "#8e5bb5", "#8c564b", "#1aa6b7"};
  return {kPalette[index % kPalette.size()], critic + " critic"};
}

const char* probe_title(tasks::TrialType t) {
  switch (t) {
    case tasks::TrialType::Both:
      return "cue 2 given";
    case tasks::TrialType::Cue2Omitted:
      return "cue 2 omitted";
    case tasks::TrialType::RewardOmitted:
      return "reward omitted";
  }
  return "";
}

// A gnuplot datablock name: letters, digits and '_' only.
std::string block_name(const std::string& critic, tasks::CuePhase ph, tasks::TrialType pt) {
  std::string name = critic + "_" + std::string(enum_name(ph)) + "_" + std::string(enum_name(pt));
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

// gnuplot datablock: step, mean, mean - sem, mean + sem.
std::string datablock(const std::string& name, const tasks::ProbeStats& s) {
  std::ostringstream o;
  o << '$' << name << " << EOD\n";
  for (std::size_t t = 0; t < s.td_mean.size(); ++t) {
    o << t << ' ' << fmt(s.td_mean[t]) << ' ' << fmt(s.td_mean[t] - s.td_sem[t]) << ' '
      << fmt(s.td_mean[t] + s.td_sem[t]) << '\n';
  }
  o << "EOD\n";
  return o.str();
}

// One panel (phase, probe): the event marks, the title and the curves of every critic.
void cues_panel(std::ostringstream& o, const std::vector<tasks::CueResult>& results,
                const tasks::TwoCueParams& task, const tasks::CueRun& run, tasks::CuePhase ph,
                tasks::TrialType pt) {
  const tasks::TrialSpec spec = tasks::trial_spec(pt);
  o << "unset arrow\nunset label\n";
  // Omitted events stay marked, in light grey, at their scheduled time. Labels alternate
  // heights so that cue 2 and the reward (5 steps apart) do not collide.
  auto mark = [&](int step, const char* name, const char* omitted_name, bool present,
                  double label_y) {
    const char* col = present ? "#444444" : "#aaaaaa";
    o << "set arrow from " << step << ", graph 0 to " << step << ", graph 1 nohead dt 2 lc rgb '"
      << col << "' lw 1.2 back\n"
      << "set label '" << (present ? name : omitted_name) << "' at " << step + 0.3 << ", graph "
      << label_y << " left font 'Sans,10' tc rgb '" << col << "'\n";
  };
  constexpr double kLabelHigh = 0.955;
  constexpr double kLabelLow = 0.895;
  mark(task.cue1_step, "cue 1", "no cue 1", true, kLabelHigh);
  mark(task.cue2_step, "cue 2", "no cue 2", spec.cue2, kLabelLow);
  mark(task.reward_step, "reward", "no reward", spec.reward, kLabelHigh);
  o << "set title '" << (ph == tasks::CuePhase::Early ? "early" : "late") << " (after "
    << (ph == tasks::CuePhase::Early ? run.early : run.late) << " trials), " << probe_title(pt)
    << "'\n";
  o << "plot 0 notitle lc rgb '#888888' lw 1";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const tasks::CueResult& r = results[i];
    const std::string name = block_name(r.critic, ph, pt);
    const CriticStyle st = style(r.critic, task.input_code, i);
    o << ", $" << name << " using 1:3:4 with filledcurves lc rgb '" << st.color << "' notitle"
      << ", $" << name << " using 1:2 with linespoints pt 7 ps 0.6 lw 2 lc rgb '" << st.color
      << "' title '" << st.label << "'";
  }
  o << "\n";
}

}  // namespace

std::string cues_script(const std::vector<tasks::CueResult>& results,
                        const tasks::TwoCueParams& task, const tasks::CueRun& run,
                        const CuePlot& plot) {
  std::ostringstream o;
  double lo = 0.0;
  double hi = 0.0;
  for (const tasks::CueResult& r : results) {
    for (tasks::CuePhase ph : tasks::kCuePhases) {
      for (tasks::TrialType pt : plot.probes) {
        const auto& s = r.at(ph, pt);
        for (std::size_t t = 0; t < s.td_mean.size(); ++t) {
          lo = std::min(lo, s.td_mean[t] - s.td_sem[t]);
          hi = std::max(hi, s.td_mean[t] + s.td_sem[t]);
        }
        o << datablock(block_name(r.critic, ph, pt), s);
      }
    }
  }
  const double pad = 0.08 * (hi - lo + 1e-12);
  o << "set terminal pngcairo size " << plot.width << "," << plot.height
    << " font 'Sans,12' enhanced\n"
    << "set output\n"
    << "set multiplot layout 2," << plot.probes.size() << " title \"" << plot.title
    << "\\n{/*0.8 mean of " << (results.empty() ? 0 : results.front().nets)
    << " critics per curve; band = ±1 SEM, mostly thinner than the line}\" font 'Sans,15'\n"
    << "set xrange [-0.5:" << task.trial_steps - 0.5 << "]\n"
    << "set yrange [" << fmt(lo - pad) << ":" << fmt(hi + pad) << "]\n"
    << "set xtics 0,5\nset mxtics 5\nset grid ytics lc rgb '#dddddd'\n"
    << "set xlabel 'step within trial (0-based)'\n"
    << "set ylabel 'TD signal {/Symbol d}(t)'\n"
    // The steps before cue 1 are flat at 0 in every panel: room for the key.
    << "set key at graph 0.02, graph 0.86 left top box opaque font 'Sans,10' samplen 2\n"
    << "set style fill transparent solid 0.22 noborder\n";
  for (tasks::CuePhase ph : tasks::kCuePhases) {
    for (tasks::TrialType pt : plot.probes) cues_panel(o, results, task, run, ph, pt);
  }
  o << "unset multiplot\n";
  return o.str();
}

}  // namespace cac::app

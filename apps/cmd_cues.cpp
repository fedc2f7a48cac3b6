// `cac cues`: the Figure 3 reproduction. Trains the cascade critic and/or the TD(lambda)
// baseline on the two-cue task, writes td.csv, summary.csv, timeline.json, config.json, fig3.png.
#include <array>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cac/apps/cli_util.h"
#include "cac/apps/commands.h"
#include "cac/apps/gnuplot.h"
#include "cac/apps/plot_scripts.h"
#include "cac/base/csv.h"
#include "cac/base/enum_names.h"
#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/fileio.h"
#include "cac/base/interrupt.h"
#include "cac/base/number.h"
#include "cac/base/params.h"
#include "cac/core/critics/registry.h"
#include "cac/tasks/cues/two_cue_experiment.h"

namespace cac::app {

namespace {

using tasks::CuePhase;
using tasks::CueResult;
using tasks::kProbeTypes;
using tasks::TrialType;

using tasks::kCuePhases;
// The probes of the paper's figure (the reward-omitted probe is in the CSVs and omission.png).
constexpr std::array<TrialType, 2> kFigureProbes = {TrialType::Both, TrialType::Cue2Omitted};

struct CuesOptions {
  std::string critic = "both";
  std::string nets = "100";
  std::string early = "100";
  std::string late = "400";
  std::string seed = "1";
  std::string out = "out/cues";
  std::vector<std::string> sets;
  bool quiet = false;
  bool overwrite = false;
  std::string progress_interval;  // empty: the default
};

// Nine significant digits: the files' format since their first version.
constexpr int kCueDigits = 9;

std::string fmt(double v) { return format_significant(v, kCueDigits); }

// One registered critic by name, or "both", the figure's two (checked by the experiment).
std::vector<std::string> parse_critics(const std::string& s) {
  if (s == "both") return tasks::figure_critics();
  return {s};
}

// A count of the run: an integer the run's int fields hold; CueRun::validate has the limits.
int parse_count(const char* flag, const std::string& text) {
  const long long v = parse_int(flag, text);
  if (v < 0 || v > std::numeric_limits<int>::max()) {
    throw UsageError(std::string(flag) + ": '" + excerpt(text) + "' is out of range");
  }
  return static_cast<int>(v);
}

// The steps at which the figure and summary read off the responses.
struct EventSteps {
  int cue1, cue2, reward;
};

std::string td_csv(const std::vector<CueResult>& results) {
  CsvTable csv{"critic", "phase", "probe", "step", "td_mean", "td_sem", "value_mean"};
  for (const CueResult& r : results) {
    for (CuePhase ph : kCuePhases) {
      for (TrialType pt : kProbeTypes) {
        const tasks::ProbeStats& s = r.at(ph, pt);
        for (std::size_t t = 0; t < s.td_mean.size(); ++t) {
          csv.add(r.critic).add(enum_name(ph)).add(enum_name(pt)).add(t);
          csv.add(fmt(s.td_mean[t])).add(fmt(s.td_sem[t])).add(fmt(s.value_mean[t]));
          csv.end_row();
        }
      }
    }
  }
  return csv.text();
}

std::string summary_csv(const std::vector<CueResult>& results, const EventSteps& ev,
                        tasks::InputCode code) {
  CsvTable csv{"critic", "phase", "probe", "event", "step", "td_mean", "td_sem", "input_code"};
  for (const CueResult& r : results) {
    for (CuePhase ph : kCuePhases) {
      for (TrialType pt : kProbeTypes) {
        const tasks::ProbeStats& s = r.at(ph, pt);
        for (const auto& [name, step] : {std::pair{"cue1", ev.cue1}, std::pair{"cue2", ev.cue2},
                                         std::pair{"reward", ev.reward}}) {
          csv.add(r.critic).add(enum_name(ph)).add(enum_name(pt)).add(name).add(step);
          csv.add(fmt(s.td_at(step))).add(fmt(s.sem_at(step))).add(enum_name(code));
          csv.end_row();
        }
      }
    }
  }
  return csv.text();
}

nlohmann::json timeline_json(const tasks::TwoCueParams& t) {
  nlohmann::json events = nlohmann::json::array();
  for (const tasks::Event& e : tasks::event_table(t)) {
    events.push_back({{"step", e.step},
                      {"signal", std::string(enum_name(e.signal))},
                      {"condition", std::string(enum_name(e.condition))}});
  }
  return {
      {"step_indexing", "0-based steps within a trial"},
      {"trial_steps", t.trial_steps},
      {"cue1_step", t.cue1_step},
      {"cue2_step", t.cue2_step},
      {"reward_step", t.reward_step},
      {"pre_reward_pulse_step", t.reward_step - 1},
      {"post_reward_pulse_step", t.reward_step},
      {"gap_steps", t.gap_steps},
      {"decay", t.decay},
      {"reward", t.reward},
      {"pulse_reading", t.pre_pulse_always ? "pre-reward pulse on every trial (timing signal)"
                                           : "literal: both reward pulses only on rewarded trials"},
      {"probabilities",
       {{"cue2", t.p_both}, {"nocue2", t.p_cue2_omitted}, {"noreward", t.p_reward_omitted}}},
      {"events", events},
  };
}

// The responses the paper discusses, on stdout.
void print_summary(const std::vector<CueResult>& results, const tasks::CueRun& run,
                   const EventSteps& ev) {
  std::printf("%-9s %-5s %-8s %22s %22s %22s\n", "critic", "phase", "probe", "cue1 (mean±sem)",
              "cue2", "reward");
  for (const CueResult& r : results) {
    const std::string& critic = r.critic;
    for (CuePhase ph : kCuePhases) {
      for (TrialType pt : kProbeTypes) {
        const auto& s = r.at(ph, pt);
        std::printf("%-9s %-5s %-8s", critic.c_str(), std::string(enum_name(ph)).c_str(),
                    std::string(enum_name(pt)).c_str());
        for (int step : {ev.cue1, ev.cue2, ev.reward})
          std::printf(" %+11.5f ± %8.5f", s.td_at(step), s.sem_at(step));
        std::printf("\n");
      }
    }
    std::printf("%-9s %d nets x %d trials: wall %.3f s, cpu %.3f s\n", critic.c_str(), r.nets,
                run.late, r.wall_s, r.cpu_s);
  }
}

// fig3.png, then omission.png; a one-line reason if gnuplot could not draw them.
std::string plot_figures(const std::vector<CueResult>& results, const tasks::TwoCueParams& t,
                         const tasks::CueRun& run, const std::filesystem::path& out) {
  constexpr int kFigWidth = 1500;
  constexpr int kFigHeight = 1000;
  const std::string code = ", input code " + std::string(enum_name(t.input_code));
  const CuePlot fig3{{kFigureProbes.begin(), kFigureProbes.end()},
                     "Two-cue conditioning: TD signal per step (cf. paper Fig. 3)" + code,
                     kFigWidth,
                     kFigHeight};
  std::string why = run_gnuplot(cues_script(results, t, run, fig3), out / "fig3.png");
  if (!why.empty()) return why;
  const CuePlot omission{{TrialType::RewardOmitted},
                         "Reward omitted (both cues, no reward)" + code,
                         kFigWidth / 2,
                         kFigHeight};
  return run_gnuplot(cues_script(results, t, run, omission), out / "omission.png");
}

void run_cues(const CuesOptions& opt) {
  const std::vector<std::string> critics = parse_critics(opt.critic);
  tasks::CueExperimentParams params(critics);
  tasks::CueRun run;
  run.nets = parse_count("--nets", opt.nets);
  run.early = parse_count("--early", opt.early);
  run.late = parse_count("--late", opt.late);
  const double record_interval = progress_interval(opt.progress_interval);
  const long long seed = parse_int("--seed", opt.seed);
  if (seed < 0) throw UsageError("--seed: must be >= 0, got " + opt.seed);
  run.seed = static_cast<std::uint64_t>(seed);
  run.validate();
  std::vector<Setting> sets;
  for (const std::string& s : opt.sets) sets.push_back(parse_assignment(s));
  apply_settings(params, std::move(sets));
  params.validate();

  const OutDir claim(out_dir("--out", opt.out), "cues",
                     {"config.json", "td.csv", "summary.csv", "timeline.json", "result.json",
                      "fig3.png", "omission.png"},
                     opt.overwrite);
  const std::filesystem::path& out = claim.path();
  nlohmann::json config = {{"command", "cues"},    {"version", CAC_VERSION},
                           {"critic", opt.critic}, {"seed", run.seed},
                           {"nets", run.nets},     {"early", run.early},
                           {"late", run.late},     {"params", params_to_json(params)}};
  write_file_atomic(out / "config.json", config.dump(2) + "\n");

  std::vector<CueResult> results;
  Progress progress({opt.quiet, record_interval, "cac cues", "nets"});
  const long long all_nets = static_cast<long long>(critics.size()) * run.nets;
  long long nets_before = 0;  // of the critics already run
  for (const std::string& name : critics) {
    results.push_back(tasks::run_cue_experiment(params, name, run, [&](int done) {
      throw_if_interrupted();  // nothing is written before every net finished
      progress.update(nets_before + done, all_nets, [&] {
        return "cues: " + name + " net " + std::to_string(done) + "/" + std::to_string(run.nets);
      });
    }));
    nets_before += run.nets;
  }
  progress.finish();

  const tasks::TwoCueParams& t = params.task;
  const EventSteps ev{t.cue1_step, t.cue2_step, t.reward_step};
  write_file_atomic(out / "td.csv", td_csv(results));
  write_file_atomic(out / "summary.csv", summary_csv(results, ev, t.input_code));
  write_file_atomic(out / "timeline.json", timeline_json(t).dump(2) + "\n");
  nlohmann::json result = nlohmann::json::object();
  for (const CueResult& r : results) {
    result[r.critic] = {
        {"nets", r.nets}, {"trials", run.late}, {"wall_s", r.wall_s}, {"cpu_s", r.cpu_s}};
  }
  write_file_atomic(out / "result.json", result.dump(2) + "\n");
  print_summary(results, run, ev);
  const std::string why = plot_figures(results, t, run, out);
  if (!why.empty() && !opt.quiet) std::cerr << "cac cues: warning: " << excerpt_path(why) << "\n";
}

void setup_cues(CLI::App& app) {
  auto opt = std::make_shared<CuesOptions>();
  CLI::App* cmd = app.add_subcommand("cues",
                                     "Two-cue conditioning, the Figure 3 reproduction: TD signal "
                                     "of the cascade critic and of TD(lambda)");
  const std::vector<std::string> both = tasks::figure_critics();
  cmd->add_option("--critic", opt->critic,
                  core::critic_parts().choices(" | ") + " | both (" + both.front() + " and " +
                      both.back() + ", the default)");
  cmd->add_option("--nets", opt->nets,
                  "independently seeded critics averaged per step (default 100)");
  cmd->add_option("--early", opt->early, "training trials before the early probes (default 100)");
  cmd->add_option("--late", opt->late, "training trials before the late probes (default 400)");
  cmd->add_option("--seed", opt->seed,
                  "root seed; net i derives its seeds from (seed, i) (default 1)");
  cmd->add_option("--out", opt->out, "output directory (default out/cues)");
  cmd->add_option("--set", opt->sets,
                  "KEY=VALUE parameter override, repeatable (task.*, and CRITIC.* for each critic "
                  "of the run, e.g. " +
                      both.front() + ".gamma)");
  cmd->add_flag("--quiet", opt->quiet, "no progress line and no plot warning");
  cmd->add_flag("--overwrite", opt->overwrite,
                "replace the results of an earlier run in --out (refused otherwise)");
  add_progress_interval_option(cmd, opt->progress_interval);
  cmd->callback([opt] { run_cues(*opt); });
}

}  // namespace

CAC_REGISTER_COMMAND("cues", 50, setup_cues)

}  // namespace cac::app

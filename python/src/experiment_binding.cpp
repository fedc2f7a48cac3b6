// cac._cac.train and cac._cac.two_cue: one trial of `cac train` and the two-cue experiment of
// `cac cues`, on the same presets, keys and seeds, with the GIL released while they run.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "cac/base/enum_names.h"
#include "cac/base/error.h"
#include "cac/base/params.h"
#include "cac/core/critics/registry.h"
#include "cac/tasks/cartpole/cartpole_trial.h"
#include "cac/tasks/cues/two_cue_experiment.h"
#include "cac/tasks/presets/run_resolver.h"
#include "env_core.h"
#include "numpy_io.h"
#include "settings.h"

namespace cac::python {

namespace py = pybind11;

namespace {

// The epochs as columns, the names of epochs.csv (outcome "success" | "fail", failure "none" |
// "angle" | "track"), and success as a bool array beside outcome.
py::dict epoch_columns(const std::vector<tasks::EpochRecord>& log) {
  const auto n = static_cast<py::ssize_t>(log.size());
  py::array_t<int> epoch(n);
  py::array_t<long long> steps(n);
  py::array_t<double> balanced(n);
  py::array_t<bool> success(n);
  py::array_t<double> episode_return(n);
  py::list outcome;
  py::list failure;
  for (py::ssize_t i = 0; i < n; ++i) {
    const tasks::EpochRecord& e = log[static_cast<std::size_t>(i)];
    epoch.mutable_at(i) = e.epoch;
    steps.mutable_at(i) = e.steps;
    balanced.mutable_at(i) = e.balanced_s;
    success.mutable_at(i) = e.success;
    episode_return.mutable_at(i) = e.episode_return;
    outcome.append(e.success ? "success" : "fail");
    failure.append(std::string(enum_name(e.failure)));
  }
  const py::module_ np = py::module_::import("numpy");
  py::dict d;
  d["epoch"] = epoch;
  d["steps"] = steps;
  d["balanced_s"] = balanced;
  d["outcome"] = np.attr("array")(outcome);
  d["return"] = episode_return;
  d["failure"] = np.attr("array")(failure);
  d["success"] = success;
  return d;
}

// `cac train --task TASK --algo ALGO --dt DT --seed SEED --max-epochs N --set KEY=VALUE...`
// without the files: keys are full ("task.a_max", "agent.actor.noise_std"). The run resolver
// of the CLI decides everything, defaults included (None = the flag not given).
py::dict train(const py::object& task_arg, const py::object& algo_arg, const py::object& dt_arg,
               const py::object& seed_arg, const py::object& max_epochs_arg,
               const py::object& tuned_for_arg, const py::kwargs& params) {
  tasks::RunRequest q;
  q.dt_name = "dt";
  q.seed_name = "seed";
  q.max_epochs_name = "max_epochs";
  if (!task_arg.is_none()) q.task = task_arg.cast<std::string>();
  if (!algo_arg.is_none()) q.algo = algo_arg.cast<std::string>();
  if (!tuned_for_arg.is_none()) q.tuned_for = tuned_for_arg.cast<std::string>();
  if (!dt_arg.is_none()) q.dt = read_real(dt_arg, "dt");
  const auto seed = read_seed(seed_arg);
  if (!seed) throw UsageError("seed: a trial needs an integer seed >= 0");
  q.seed = *seed;
  if (!max_epochs_arg.is_none()) {
    q.max_epochs = read_int(max_epochs_arg, "max_epochs", 1, tasks::kMaxRunEpochs);
  }
  q.sets = kwargs_as_sets(params, "");
  const tasks::ResolvedRun run = tasks::resolve_run(q);
  const tasks::TrainConfig& cfg = run.cfg();
  const double dt = run.dt;
  const int max_epochs = run.max_epochs;
  tasks::TrialResult t;
  {
    const py::gil_scoped_release release;
    t = tasks::run_trial(cfg, dt, run.seed, max_epochs);
  }
  py::dict out;
  out["algo"] = run.algo();
  out["preset"] = run.learner.preset;
  out["task"] = run.learner.task;
  out["tuned_for"] = run.learner.tuned_for;
  out["dt"] = dt;
  out["seed"] = run.seed;
  out["max_epochs"] = max_epochs;
  out["success"] = t.success();
  out["epochs_to_success"] =
      t.epochs_to_success ? py::object(py::int_(*t.epochs_to_success)) : py::object(py::none());
  out["epochs"] = t.epochs;
  out["steps"] = t.steps;
  out["wall_s"] = t.wall_s;
  out["log"] = epoch_columns(t.log);
  out["agent"] = wrap_agent(std::move(t.agent));
  return out;
}

// What `cac cues` would run for these arguments, checked as it checks them (the counts are
// Python integers of any size, refused as out of range rather than wrapped).
struct CueSetup {
  tasks::CueRun run;
  tasks::CueExperimentParams params;
};
CueSetup cue_setup(const std::string& critic_name, const py::object& nets, const py::object& early,
                   const py::object& late, const py::object& seed_arg, const py::kwargs& params) {
  // The range `cac cues` parses a count in; CueRun::validate has the limits.
  constexpr long long kIntMax = std::numeric_limits<int>::max();
  // An unknown critic first, as `cac cues` names it.
  CueSetup c{{}, tasks::CueExperimentParams({critic_name})};
  c.run.nets = static_cast<int>(read_int(nets, "--nets", 0, kIntMax));
  c.run.early = static_cast<int>(read_int(early, "--early", 0, kIntMax));
  c.run.late = static_cast<int>(read_int(late, "--late", 0, kIntMax));
  const auto seed = read_seed(seed_arg);
  if (!seed) throw UsageError("seed: the experiment needs an integer seed >= 0");
  c.run.seed = *seed;
  c.run.validate();
  apply_kwargs(c.params, params, "");
  c.params.validate();
  return c;
}

// One critic's run of `cac cues`: td.csv's columns (phase, probe, step, td_mean, td_sem,
// value_mean), one row per probe step.
py::dict two_cue(const std::string& critic_name, const py::object& nets, const py::object& early,
                 const py::object& late, const py::object& seed_arg, const py::kwargs& params) {
  const CueSetup c = cue_setup(critic_name, nets, early, late, seed_arg, params);
  const tasks::CueRun& run = c.run;
  const tasks::CueExperimentParams& p = c.params;
  tasks::CueResult r;
  {
    const py::gil_scoped_release release;
    r = tasks::run_cue_experiment(p, critic_name, run);
  }
  py::list phase, probe;
  std::vector<int> step;
  std::vector<double> td_mean, td_sem, value_mean;
  for (const tasks::CuePhase ph : tasks::kCuePhases) {
    for (const tasks::TrialType pt : tasks::kProbeTypes) {
      const tasks::ProbeStats& s = r.at(ph, pt);
      for (std::size_t k = 0; k < s.td_mean.size(); ++k) {
        phase.append(std::string(enum_name(ph)));
        probe.append(std::string(enum_name(pt)));
        step.push_back(static_cast<int>(k));
        td_mean.push_back(s.td_mean[k]);
        td_sem.push_back(s.td_sem[k]);
        value_mean.push_back(s.value_mean[k]);
      }
    }
  }
  py::dict out;
  out["phase"] = phase;
  out["probe"] = probe;
  out["step"] = py::array_t<int>(static_cast<py::ssize_t>(step.size()), step.data());
  out["td_mean"] = to_numpy(td_mean);
  out["td_sem"] = to_numpy(td_sem);
  out["value_mean"] = to_numpy(value_mean);
  out["wall_s"] = r.wall_s;
  return out;
}

}  // namespace

void bind_experiments(py::module_& m) {
  m.def("train", &train, py::arg("task") = py::none(), py::arg("algo") = py::none(),
        py::arg("dt") = py::none(), py::arg("seed") = 1, py::arg("max_epochs") = py::none(),
        py::arg("tuned_for") = py::none(),
        "One training trial, as `cac train` (keys of --set as keyword arguments)");
  m.def(
      "critics", [] { return core::critic_parts().names(); },
      "The registered critics' names (any of them runs the two-cue experiment)");
  m.def(
      "figure_critics", [] { return tasks::figure_critics(); },
      "The critics of the paper's Figure 3 (`cac cues --critic both`)");
  m.def("two_cue", &two_cue, py::arg("critic") = "cascade", py::arg("nets") = 100,
        py::arg("early") = 100, py::arg("late") = 400, py::arg("seed") = 1,
        "One critic of the two-cue experiment, as `cac cues` (td.csv's columns)");
  m.def(
      "check_two_cue",
      [](const std::string& critic, const py::object& nets, const py::object& early,
         const py::object& late, const py::object& seed,
         const py::kwargs& params) { (void)cue_setup(critic, nets, early, late, seed, params); },
      py::arg("critic") = "cascade", py::arg("nets") = 100, py::arg("early") = 100,
      py::arg("late") = 400, py::arg("seed") = 1,
      "Refuses (ValueError) what two_cue would refuse for these arguments, without running it");
}

}  // namespace cac::python

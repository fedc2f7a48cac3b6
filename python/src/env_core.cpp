// The Gymnasium episode protocol over tasks::CartPoleTask (see env_core.h).
#include "env_core.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cac/base/error.h"
#include "cac/base/number.h"
#include "cac/base/params.h"
#include "cac/tasks/cartpole/cartpole_trial.h"
#include "cac/tasks/cartpole/trial_limits.h"
#include "cac/tasks/presets/preset_store.h"
#include "numpy_io.h"
#include "settings.h"

namespace cac::python {

namespace py = pybind11;

tasks::CartPoleTaskParams task_params(const std::string& task, const std::string& engine,
                                      const py::kwargs& params) {
  // The task preset on its own, without an algorithm's adjustment (asace's boxes are
  // observation="boxes").
  tasks::TrainConfig cfg;
  tasks::apply_keys(cfg, tasks::PresetStore::shipped().task(task).set, "task " + task);
  set_param(cfg, "task.engine", engine);
  apply_kwargs(cfg, params, "task.");
  cfg.task.validate();
  return cfg.task;
}

double task_dt(const std::string& task, const py::object& dt) {
  const tasks::TaskDef& preset = tasks::PresetStore::shipped().task(task);
  // The task file's default is in range (the store checks it); a given one is checked with
  // the task by EnvCore.
  return dt.is_none() ? preset.default_dt : read_real(dt, "dt");
}

namespace {

// The task, once what a trial would refuse of it at dt is refused (before it is built).
const tasks::CartPoleTaskParams& checked(const tasks::CartPoleTaskParams& params, double dt) {
  tasks::check_task(params, dt, "dt");
  return params;
}

}  // namespace

EnvCore::EnvCore(const tasks::CartPoleTaskParams& params, double dt, sim::BulletBody body)
    : task_(checked(params, dt), dt, body) {}

std::span<const double> EnvCore::reset(std::optional<std::uint64_t> seed,
                                       const std::optional<sim::CartPoleState>& start) {
  if (seed) {
    root_ = *seed;
    seeded_ = true;
    episode_ = 0;
  } else if (!seeded_) {
    root_ = entropy_seed();
    seeded_ = true;
  }
  ++episode_;
  done_ = false;
  last_input_ = 0.0;
  const std::span<const double> obs = task_.reset(tasks::epoch_seed(root_, episode_));
  if (!start) return obs;
  if (!sim::finite(*start)) throw UsageError("options['state']: must be four finite numbers");
  return task_.reset_to(*start);  // the input noise continues from the episode's seed
}

tasks::StepResult EnvCore::step(double action) {
  if (done_) throw std::logic_error("step() after the episode ended: call reset() first");
  if (!std::isfinite(action)) {
    throw UsageError("action: " + format_double(action) + " is not a finite number");
  }
  const tasks::StepResult r = task_.step(std::span<const double>(&action, 1));
  last_input_ = action_max(task_.params()) * std::clamp(action, -1.0, 1.0);
  done_ = r.terminated || r.truncated;
  return r;
}

double action_max(const tasks::CartPoleTaskParams& t) {
  return t.actuation == sim::Actuation::Force ? t.f_max : t.a_max;
}

}  // namespace cac::python

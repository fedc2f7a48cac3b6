// The cart-pole task of tasks/ with the Gymnasium episode protocol on top: per-episode seeds as
// `cac train` derives them, step-after-end checks, and the last input (for the frame overlay).
// Shared by the single environment, the vector environment and the frame renderer.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include <pybind11/pybind11.h>

#include "cac/sim/cartpole_engine.h"
#include "cac/sim/cartpole_types.h"
#include "cac/tasks/cartpole/cartpole_task.h"

namespace cac::python {

// The task preset `task` (tasks::task_preset), engine and `--set task.*` keyword arguments,
// validated. Throws UsageError with the CLI's messages.
tasks::CartPoleTaskParams task_params(const std::string& task, const std::string& engine,
                                      const pybind11::kwargs& params);
// dt as given (a real number), or the task preset's default when none.
double task_dt(const std::string& task, const pybind11::object& dt);

// Everything an EnvCore carries between calls: restore() continues bit for bit (get_state(),
// set_state() and pickling of cac.CartPoleEnv).
struct EnvSnapshot {
  tasks::CartPoleTaskSnapshot task;
  std::uint64_t root = 0;
  bool seeded = false;
  int episode = 0;
  bool done = true;
  double last_input = 0.0;
};

class EnvCore {
 public:
  // Throws UsageError for what a trial of `cac train` would refuse of the task at dt
  // (tasks::check_task: dt's range, the substeps and epoch-length limits), naming "dt" or the key.
  // body: a Bullet engine's own multibody or the thread's (the vector env's; the same results).
  EnvCore(const tasks::CartPoleTaskParams& params, double dt,
          sim::BulletBody body = sim::BulletBody::Own);

  // A seed: restarts the episode count from that root (episode 1 draws with
  // tasks::epoch_seed(seed, 1), as epoch 1 of `cac train --seed SEED`); none: the next episode
  // of the current root (drawn from the OS's entropy if never seeded). `start` (optional) puts
  // the cart-pole in that state instead of drawing one.
  std::span<const double> reset(std::optional<std::uint64_t> seed,
                                const std::optional<sim::CartPoleState>& start);
  // Throws std::logic_error after the episode ended, UsageError for a non-finite action.
  tasks::StepResult step(double action);

  EnvSnapshot snapshot() const {
    return {task_.snapshot(), root_, seeded_, episode_, done_, last_input_};
  }
  // Throws UsageError (from tasks::CartPoleTask::restore) for a snapshot of another shape.
  void restore(const EnvSnapshot& s) {
    task_.restore(s.task);
    root_ = s.root;
    seeded_ = s.seeded;
    episode_ = s.episode;
    done_ = s.done;
    last_input_ = s.last_input;
  }

  const tasks::CartPoleTask& task() const { return task_; }
  bool done() const { return done_; }
  int episode() const { return episode_; }
  std::uint64_t root_seed() const { return root_; }
  double last_input() const { return last_input_; }  // [N] or [m/s^2] applied by the last step

 private:
  tasks::CartPoleTask task_;
  std::uint64_t root_ = 0;
  bool seeded_ = false;
  int episode_ = 0;
  bool done_ = true;
  double last_input_ = 0.0;
};

// The input at action +-1: acceleration [m/s^2] or force [N].
double action_max(const tasks::CartPoleTaskParams& t);

}  // namespace cac::python

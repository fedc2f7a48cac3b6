// The task presets: paper2014 (Johard & Ruffaldi 2014, §IV-A: the default) and bsa1983 (Barto,
// Sutton & Anderson 1983). docs/asace.md has the rules and the reasons.
#include "tasks/task_presets.h"

#include <array>

#include "base/error.h"
#include "tasks/swingup_presets.h"

namespace cac::tasks {

namespace {

// Barto, Sutton & Anderson (1983), p. 841: 12 deg and +-2.4 m failure on a fixed track,
// +-10 N bang-bang force, dt 0.02 s, start at rest at the centre, success after 100,000 steps
// without failure, a run ends after 100 failures. No observation noise.
constexpr double kBsaFailThetaDeg = 12.0;  // [deg]
constexpr double kBsaTrack = 2.4;          // [m]
constexpr double kBsaForce = 10.0;         // [N]
constexpr int kBsaSuccessSteps = 100000;
constexpr int kBsaMaxFailures = 100;

void paper2014(TrainConfig&) {}  // the defaults of CartPoleTaskParams are this protocol

void bsa1983(TrainConfig& cfg) {
  CartPoleTaskParams& t = cfg.task;
  t.actuation = sim::Actuation::Force;
  t.f_max = kBsaForce;
  t.track = Track::Absolute;
  t.fail_theta_deg = kBsaFailThetaDeg;
  t.fail_x = kBsaTrack;
  t.init_theta_deg = 0.0;
  t.init_x = 0.0;
  t.init_x_dot = 0.0;
  t.init_theta_dot = 0.0;
  t.success_steps = kBsaSuccessSteps;
  t.successes_to_win = 1;
  t.max_failures = kBsaMaxFailures;
  t.obs_noise_std = 0.0;
  // CAC and PG see the cart too: on a fixed track the cart's position matters (the boxes of
  // asace include it already).
  t.observe_cart = true;
}

// The long-horizon cart-pole (issue 11, E2): the paper's physics and start, the cart observed
// by actor and critic, a fixed +-2.4 m track, and 60 s balances, three in a row. With the
// 36 deg angle limit a falling pole is caught within about a second; over 60 s the cart's slow
// drift off the track, whose cause lies seconds back, becomes the main way to fail.
constexpr double kLongSuccessS = 60.0;  // [s]

void long_horizon(TrainConfig& cfg) { long_horizon_task(cfg.task); }

constexpr std::array kTasks{
    TaskPreset{"paper2014", "Johard & Ruffaldi 2014: 36 deg, 2.4 m from the start, 10 s, 3 wins",
               0.01, "0.04,0.02,0.01,0.005,0.0025", paper2014, "cac-rbf-ct"},
    TaskPreset{"bsa1983",
               "Barto, Sutton & Anderson 1983: 12 deg, fixed 2.4 m track, +-10 N, 100,000 steps, "
               "100 failures",
               0.02, "0.02", bsa1983},
    TaskPreset{"swingup",
               "swing-up from hanging: free joint, fixed 2.4 m track, +-5 m/s^2, cos(theta) dt "
               "reward, 20 s, upright the last 10 s, 3 wins",
               0.01, "0.01", apply_swingup},
    TaskPreset{"long",
               "long horizon: paper2014 physics and start, cart observed, fixed 2.4 m track, 60 s, "
               "3 wins",
               0.01, "0.02,0.01,0.005,0.0025", long_horizon},
};

}  // namespace

void long_horizon_task(CartPoleTaskParams& t) {
  t.track = Track::Absolute;
  t.observe_cart = true;
  t.success_s = kLongSuccessS;
}

std::vector<std::string> task_preset_names() {
  std::vector<std::string> names;
  names.reserve(kTasks.size());
  for (const auto& t : kTasks) names.emplace_back(t.name);
  return names;
}

std::string task_preset_list(std::string_view separator) {
  std::string list;
  for (const auto& t : kTasks) {
    if (!list.empty()) list += separator;
    list += t.name;
  }
  return list;
}

const TaskPreset& task_preset(std::string_view name) {
  for (const auto& t : kTasks) {
    if (t.name == name) return t;
  }
  throw UsageError("--task: unknown task '" + std::string(name) + "' (" + task_preset_list(" | ") +
                   ")");
}

TrainConfig preset(std::string_view algo, std::string_view task) {
  const TaskPreset& t = task_preset(task);  // the task first: its error names --task
  TrainConfig cfg = preset(algo);
  t.apply(cfg);
  return cfg;
}

}  // namespace cac::tasks

// The cart-pole balancing task of the paper's §IV-A as an environment in the Gymnasium /
// dm_env shape: reset(seed) -> observation, step(action) -> {observation, reward, terminated,
// truncated}. Physics comes from sim::CartPoleEngine (Bullet by default); no Bullet types here.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cac/base/enum_names.h"
#include "cac/base/params_box.h"
#include "cac/base/rng.h"
#include "cac/sim/cartpole_engine.h"
#include "cac/sim/cartpole_types.h"
#include "cac/tasks/cartpole/observation.h"
#include "cac/tasks/cartpole/observations/registry.h"

namespace cac::tasks {

// Where the track's failure limit fail_x is measured from.
enum class Track {
  Relative,  // from the epoch's own start position (the paper's rule)
  Absolute,  // from x = 0 (Barto, Sutton & Anderson 1983: a fixed +-2.4 m track)
};
constexpr auto enum_names(Track) {
  return std::array{EnumName{Track::Relative, "relative"}, EnumName{Track::Absolute, "absolute"}};
}
constexpr std::string_view enum_noun(Track) { return "track"; }

// The reward of a step that does not fail.
enum class RewardKind {
  Constant,  // reward_step
  CosTheta,  // cos(theta) * dt: cos(theta) per second of simulated time (swing-up)
};
constexpr auto enum_names(RewardKind) {
  return std::array{EnumName{RewardKind::Constant, "constant"},
                    EnumName{RewardKind::CosTheta, "cos-theta"}};
}
constexpr std::string_view enum_noun(RewardKind) { return "reward"; }

// Everything that defines the task, with units. Defaults are the paper's protocol (§IV-A) and
// the prototype's observation scaling (spec §5). validate() throws UsageError naming a field.
struct CartPoleTaskParams {
  sim::CartPoleParams physics;  // classic Barto-Sutton-Anderson / Gymnasium cart-pole

  sim::Engine engine = sim::Engine::Bullet;  // Featherstone multibody, or the exact equations
  sim::Integrator integrator = sim::Integrator::SemiImplicitEuler;  // euler: analytic only
  int substeps = 1;  // physics steps per control step dt (the paper's "step" is one of dt)

  // Actuation: the actor's output in [-1, 1] is a prescribed cart acceleration a_max * action
  // (the paper), or a force f_max * action on the cart (1983).
  sim::Actuation actuation = sim::Actuation::Acceleration;
  double a_max = 10.0;  // [m/s^2]
  double f_max = 10.0;  // [N]

  // Epoch start, uniform in [-range, range] (paper: 1 degree, 0.8 m, 0.01 for both velocities).
  double init_theta_deg = 1.0;   // [deg]
  double init_x = 0.8;           // [m]
  double init_x_dot = 0.01;      // [m/s]
  double init_theta_dot = 0.01;  // [rad/s]
  // Centre of the start angle (swing-up: 180, hanging); the range above is around it.
  double init_theta_mean_deg = 0.0;  // [deg]

  // Failure and success (paper): |theta| > 36 deg, or the cart more than 2.4 m from its own
  // start position; success when balanced for more than 10 s (a truncation, not a terminal).
  double fail_theta_deg = 36.0;  // [deg]
  double fail_x = 2.4;           // [m] from the epoch's start position (track relative) or 0
  Track track = Track::Relative;
  double success_s = 10.0;  // [s]
  // A success after exactly this many steps instead (1983: 100,000); 0 = from success_s.
  int success_steps = 0;
  // The trial protocol: a trial succeeds after this many consecutive successful epochs (paper:
  // 3; 1983: 1) and, if max_failures > 0, is rejected after that many failed epochs (1983: 100).
  int successes_to_win = 3;
  int max_failures = 0;

  // Swing-up: the joint turns freely (no angle failure; theta is wrapped into [-pi, pi] for
  // the observation and the upright test), and with hold_s > 0 an epoch that reaches success_s
  // (then the episode length) is a success only if the pole stayed upright, |theta| <
  // hold_theta_deg, over its last hold_s seconds.
  bool free_joint = false;
  double hold_s = 0.0;           // [s]; 0 = every time-out is a success
  double hold_theta_deg = 12.0;  // [deg]

  double reward_fail = -1.0;  // reward of the failing step
  double reward_step = 0.0;   // reward of every other step (reward constant)
  RewardKind reward = RewardKind::Constant;

  // Observation: (theta, theta_dot) divided by these scales (prototype: 0.3 rad, 1.5 rad/s),
  // optionally preceded by the cart's (x - x_start, x_dot), plus Gaussian noise in scaled units
  // ("a small amount of noise ... to ensure POMDP conditions", paper §IV-A).
  // Another registered code (tasks/cartpole/observations/: boxes, trig, rbf) shows the agent
  // something else of the (noisy) state, the cart always included (obs_noise_std then applies
  // to each of the four scaled variables).
  Choice observation{observation_parts(), "scaled"};
  bool observe_cart = false;
  double theta_scale = 0.3;      // [rad]
  double theta_dot_scale = 1.5;  // [rad/s]
  double x_scale = 2.4;          // [m]
  double x_dot_scale = 1.0;      // [m/s]
  double obs_noise_std = 0.01;   // [scaled units]

  // Throws UsageError naming the first bad key (the observation code's checks included).
  void validate() const;
  // Observation length: the chosen code's (2, or 4 with observe_cart, for scaled).
  int observation_dim() const;

  template <class V>
  void visit(V& v);
};

// Which failure limit ended an epoch (angle first when both are crossed on the same step).
enum class EpochFailure {
  None,   // not a failure: the epoch ran on or timed out
  Angle,  // |theta| beyond fail_theta_deg: the pole fell
  Track,  // the cart beyond fail_x from the track's origin
};
constexpr auto enum_names(EpochFailure) {
  return std::array{EnumName{EpochFailure::None, "none"}, EnumName{EpochFailure::Angle, "angle"},
                    EnumName{EpochFailure::Track, "track"}};
}
constexpr std::string_view enum_noun(EpochFailure) { return "failure"; }

// One step's outcome. `observation` views the task's buffer: valid until the next reset/step.
struct StepResult {
  std::span<const double> observation;
  double reward = 0.0;
  bool terminated = false;                    // failure: the pole fell or the cart left its track
  EpochFailure failure = EpochFailure::None;  // which of the two (None unless terminated)
  bool truncated = false;  // time-out: balanced for more than success_s (the episode length)
  bool success = false;    // the epoch succeeded: truncated and, with hold_s > 0, held upright
};

// Everything a CartPoleTask carries from step to step: restore() of a snapshot continues bit
// for bit as the task it was taken from (physics, input-noise generator, epoch counters and the
// current observation). Plain data, for get_state()/set_state() and pickling in Python.
struct CartPoleTaskSnapshot {
  sim::CartPoleState physics;  // the engine's state (engines have no other history)
  RngState rng;
  sim::CartPoleState start;  // the epoch's start (the relative track's origin)
  long long steps = 0;
  long long last_unheld_step = 0;
  bool done = true;
  std::vector<double> observation;
};

class CartPoleTask {
 public:
  // Builds the engine named in params (validated first; throws UsageError); a Bullet engine
  // with its own multibody or the thread's (sim::BulletBody: the same results).
  explicit CartPoleTask(const CartPoleTaskParams& params, double dt,
                        sim::BulletBody body = sim::BulletBody::Own);
  ~CartPoleTask();
  CartPoleTask(const CartPoleTask&) = delete;
  CartPoleTask& operator=(const CartPoleTask&) = delete;
  CartPoleTask(CartPoleTask&&) noexcept;
  CartPoleTask& operator=(CartPoleTask&&) noexcept;

  // Starts an epoch: reseeds the task's generator with `seed`, draws the start state and
  // returns the first observation. Everything random in the epoch (start, input noise) comes
  // from `seed` alone.
  std::span<const double> reset(std::uint64_t seed);
  // Starts an epoch from a given state (tests, replays); the input-noise stream continues.
  std::span<const double> reset_to(const sim::CartPoleState& start);

  // Applies acceleration a_max * clamp(action[0], -1, 1) (or force f_max * it) for dt (in
  // `substeps` physics steps).
  // Throws RuntimeFailure on a non-finite action or state; std::logic_error after an epoch end.
  StepResult step(std::span<const double> action);

  const CartPoleTaskParams& params() const { return params_; }
  double dt() const { return dt_; }
  sim::CartPoleState state() const;
  const sim::CartPoleState& start_state() const { return start_; }
  long long steps() const { return steps_; }                  // steps in this epoch
  double balanced_s() const { return steps_ * dt_; }          // time survived in this epoch [s]
  long long success_steps() const { return success_steps_; }  // steps that make a success
  int observation_dim() const { return params_.observation_dim(); }
  static constexpr int action_dim() { return 1; }
  double track_origin() const;  // x from which fail_x is measured [m]

  CartPoleTaskSnapshot snapshot() const;
  // Puts this task where `s` was taken. Throws UsageError if the observation length differs
  // from this task's or the physics state is not finite.
  void restore(const CartPoleTaskSnapshot& s);

 private:
  void observe(const sim::CartPoleState& s);
  double pole_angle(const sim::CartPoleState& s) const;   // wrapped into [-pi, pi] if free_joint
  double step_reward(const sim::CartPoleState& s) const;  // of a step that did not fail

  CartPoleTaskParams params_;
  double dt_;
  double physics_h_;
  long long success_steps_;
  double fail_theta_rad_;
  double hold_theta_rad_;
  long long hold_steps_;            // control steps that make hold_s
  long long last_unheld_step_ = 0;  // latest step whose state was not upright
  std::unique_ptr<sim::CartPoleEngine> engine_;
  Rng rng_;
  sim::CartPoleState start_{};
  long long steps_ = 0;
  bool done_ = true;
  std::vector<double> obs_;
  std::unique_ptr<ObservationCode> code_;  // of params_.observation
};

// Throws UsageError "task.init_x must be below fail_x with observation NAME, got X": a code
// over the whole track (boxes, trig, rbf) must start every epoch inside its outer edges.
void require_start_inside_track(const CartPoleTaskParams& p);

// theta wrapped into [-pi, pi] [rad].
double wrap_angle(double theta);

// The number of control steps of dt that make "balanced for more than success_s": the first
// whole step count whose time exceeds success_s (1001 at dt = 0.01 and success_s = 10).
long long success_steps_for(double success_s, double dt);

// ---- visit() (keys documented with units; config files and --set go through it) ----

namespace detail {
// sim::CartPoleParams is plain data owned by sim; this view gives it keys under "physics.".
struct PhysicsFields {
  sim::CartPoleParams& p;
  template <class V>
  void visit(V& v) {
    v("cart_mass", p.cart_mass, "cart mass [kg]");
    v("pole_mass", p.pole_mass, "pole mass, uniform rod [kg]");
    v("pole_half_length", p.pole_half_length, "pivot to pole centre of mass [m]");
    v("gravity", p.gravity, "gravitational acceleration [m/s^2]");
    v("cart_friction", p.cart_friction, "viscous cart friction [N s/m]");
    v("pole_friction", p.pole_friction, "viscous pole joint friction [N m s/rad]");
  }
};
}  // namespace detail

template <class V>
void CartPoleTaskParams::visit(V& v) {
  detail::PhysicsFields phys{physics};
  v.nested("physics", phys);
  v("engine", engine, "physics engine: bullet | analytic");
  v("integrator", integrator, "integrator: semi-implicit | euler | rk4 (analytic engine)");
  v("substeps", substeps, "physics steps per control step dt [count >= 1]");
  v.rule("actuation", actuation, "the action is a cart acceleration (a_max) or a force (f_max)");
  if (actuation == sim::Actuation::Acceleration) {
    v("a_max", a_max, "cart acceleration at action +-1 [m/s^2]");
  } else {
    v("f_max", f_max, "force on the cart at action +-1 [N]");
  }
  v("init_theta_deg", init_theta_deg, "start angle uniform in +-this [deg]");
  v("init_x", init_x, "start cart position uniform in +-this [m]");
  v("init_x_dot", init_x_dot, "start cart velocity uniform in +-this [m/s]");
  v("init_theta_dot", init_theta_dot, "start pole angular velocity uniform in +-this [rad/s]");
  v("init_theta_mean_deg", init_theta_mean_deg, "centre of the start angle (180 = hanging) [deg]");
  v("fail_theta_deg", fail_theta_deg, "failure when |theta| exceeds this [deg]");
  v("fail_x", fail_x, "failure when the cart is farther than this from the track origin [m]");
  v("track", track, "track origin: relative (the epoch's start x) | absolute (x = 0)");
  v("success_s", success_s, "success when balanced for more than this [s]");
  v("success_steps", success_steps, "success after exactly this many steps; 0 = from success_s");
  v("successes_to_win", successes_to_win, "consecutive successful epochs that win a trial");
  v("max_failures", max_failures, "failed epochs that reject a trial; 0 = no limit");
  v("free_joint", free_joint, "the pole turns freely: no angle failure, theta wrapped");
  v("hold_s", hold_s, "success also needs the pole upright over the last this [s]; 0 = off");
  v("hold_theta_deg", hold_theta_deg, "upright for hold_s: |wrapped theta| below this [deg]");
  v("reward_fail", reward_fail, "reward of the failing step");
  v("reward_step", reward_step, "reward of every other step, reward constant");
  v("reward", reward, "reward of a step: constant (reward_step) | cos-theta (cos(theta) dt)");
  v.choice_inline("observation", observation, "what the agent observes");
  v("observe_cart", observe_cart, "also observe (x - x_origin, x_dot)");
  v("theta_scale", theta_scale, "observation theta / theta_scale [rad]");
  v("theta_dot_scale", theta_dot_scale, "observation theta_dot / theta_dot_scale [rad/s]");
  v("x_scale", x_scale, "observation (x - x_start) / x_scale [m]");
  v("x_dot_scale", x_dot_scale, "observation x_dot / x_dot_scale [m/s]");
  v("obs_noise_std", obs_noise_std, "Gaussian input noise std [scaled observation units]");
}

}  // namespace cac::tasks

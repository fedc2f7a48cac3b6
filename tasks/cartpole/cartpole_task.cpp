// The cart-pole balancing environment: start distribution, observation, actuation,
// failure / success rules of the paper's §IV-A (and of 1983) on top of a sim::CartPoleEngine.
#include "cac/tasks/cartpole/cartpole_task.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "cac/base/error.h"
#include "cac/base/number.h"
#include "cac/sim/cartpole_engine.h"

namespace cac::tasks {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Relative slack when converting success_s / dt to a step count, so that 10 / 0.01 (which is
// 1000.0000000000001 or 999.9999999999999 in floating point) counts as exactly 1000 steps.
constexpr double kStepCountSlack = 1e-9;

// Numbers in messages: every digit that tells the value apart (the shortest round trip).
std::string num(double v) { return format_double(v); }

void require(bool ok, const char* key, const std::string& what, double v) {
  if (!ok) throw UsageError(std::string("task.") + key + " must be " + what + ", got " + num(v));
}
void require_positive(const char* key, double v) {
  require(std::isfinite(v) && v > 0.0, key, "finite and > 0", v);
}
void require_non_negative(const char* key, double v) {
  require(std::isfinite(v) && v >= 0.0, key, "finite and >= 0", v);
}

}  // namespace

void CartPoleTaskParams::validate() const {
  physics.validate();
  require(substeps >= 1, "substeps", "an integer >= 1", substeps);
  require_positive("a_max", a_max);
  require_positive("f_max", f_max);
  require_non_negative("init_theta_deg", init_theta_deg);
  require_non_negative("init_x", init_x);
  require_non_negative("init_x_dot", init_x_dot);
  require_non_negative("init_theta_dot", init_theta_dot);
  require(std::isfinite(init_theta_mean_deg), "init_theta_mean_deg", "finite", init_theta_mean_deg);
  require(std::isfinite(fail_theta_deg) && fail_theta_deg > 0.0 && fail_theta_deg < 180.0,
          "fail_theta_deg", "in (0, 180)", fail_theta_deg);
  require_positive("fail_x", fail_x);
  // A fixed joint fails beyond fail_theta_deg: every start must lie inside it.
  require(free_joint || std::abs(init_theta_mean_deg) + init_theta_deg < fail_theta_deg,
          "init_theta_deg", "below fail_theta_deg (with init_theta_mean_deg)", init_theta_deg);
  require_non_negative("hold_s", hold_s);
  require(std::isfinite(hold_theta_deg) && hold_theta_deg > 0.0 && hold_theta_deg < 180.0,
          "hold_theta_deg", "in (0, 180)", hold_theta_deg);
  require(hold_s < success_s || success_steps > 0, "hold_s", "below success_s", hold_s);
  require_positive("success_s", success_s);
  require(success_steps >= 0, "success_steps", "an integer >= 0", success_steps);
  require(successes_to_win >= 1, "successes_to_win", "an integer >= 1", successes_to_win);
  require(max_failures >= 0, "max_failures", "an integer >= 0", max_failures);
  require(std::isfinite(reward_fail), "reward_fail", "finite", reward_fail);
  require(std::isfinite(reward_step), "reward_step", "finite", reward_step);
  require_positive("theta_scale", theta_scale);
  require_positive("theta_dot_scale", theta_dot_scale);
  require_positive("x_scale", x_scale);
  require_positive("x_dot_scale", x_dot_scale);
  require_non_negative("obs_noise_std", obs_noise_std);
  observation.params().validate("task.");
  (void)make_observation(*this);  // the code's own checks of the task
}

int CartPoleTaskParams::observation_dim() const { return make_observation(*this)->dim(); }

void require_start_inside_track(const CartPoleTaskParams& p) {
  // A code's outer x edges are +-fail_x around the origin: a start outside them would begin
  // outside the code. (The theta edges stay inside fail_theta_deg by construction.)
  require(p.init_x < p.fail_x, "init_x",
          "below fail_x with observation " + std::string(p.observation.name()), p.init_x);
}

long long success_steps_for(double success_s, double dt) {
  return static_cast<long long>(std::floor(success_s / dt * (1.0 + kStepCountSlack))) + 1;
}

CartPoleTask::CartPoleTask(const CartPoleTaskParams& params, double dt, sim::BulletBody body)
    : params_(params),
      dt_(dt),
      physics_h_(0.0),
      success_steps_(0),
      fail_theta_rad_(0.0),
      hold_theta_rad_(0.0),
      hold_steps_(0) {
  params_.validate();
  if (!(std::isfinite(dt) && dt > 0.0))
    throw UsageError("dt must be finite and > 0, got " + num(dt));
  physics_h_ = dt_ / params_.substeps;
  success_steps_ =
      params_.success_steps > 0 ? params_.success_steps : success_steps_for(params_.success_s, dt_);
  fail_theta_rad_ = params_.fail_theta_deg * kDegToRad;
  hold_theta_rad_ = params_.hold_theta_deg * kDegToRad;
  // The states of the last hold_steps_ steps span hold_s: 1000 at dt = 0.01 and hold_s = 10.
  hold_steps_ = success_steps_for(params_.hold_s, dt_) - 1;
  engine_ = sim::make_engine(params_.engine, params_.integrator, params_.physics, body);
  code_ = make_observation(params_);
  obs_.assign(static_cast<std::size_t>(code_->dim()), 0.0);
}

CartPoleTask::~CartPoleTask() = default;
CartPoleTask::CartPoleTask(CartPoleTask&&) noexcept = default;
CartPoleTask& CartPoleTask::operator=(CartPoleTask&&) noexcept = default;

std::span<const double> CartPoleTask::reset(std::uint64_t seed) {
  rng_.reseed(seed);
  sim::CartPoleState s;
  // Draw order is part of the reproducibility contract: theta, x, x_dot, theta_dot.
  const double th = params_.init_theta_deg * kDegToRad;
  s.theta = params_.init_theta_mean_deg * kDegToRad + rng_.uniform(-th, th);
  s.x = rng_.uniform(-params_.init_x, params_.init_x);
  s.x_dot = rng_.uniform(-params_.init_x_dot, params_.init_x_dot);
  s.theta_dot = rng_.uniform(-params_.init_theta_dot, params_.init_theta_dot);
  return reset_to(s);
}

std::span<const double> CartPoleTask::reset_to(const sim::CartPoleState& start) {
  start_ = start;
  engine_->reset(start);
  steps_ = 0;
  last_unheld_step_ = 0;
  done_ = false;
  observe(start);
  return obs_;
}

sim::CartPoleState CartPoleTask::state() const { return engine_->state(); }

CartPoleTaskSnapshot CartPoleTask::snapshot() const {
  return {engine_->state(), rng_.state(), start_, steps_, last_unheld_step_, done_, obs_};
}

void CartPoleTask::restore(const CartPoleTaskSnapshot& s) {
  if (s.observation.size() != obs_.size()) {
    throw UsageError("state: observation of " + std::to_string(s.observation.size()) +
                     " values, the task has " + std::to_string(obs_.size()));
  }
  if (!sim::finite(s.physics) || !sim::finite(s.start)) {
    throw UsageError("state: the physics state must be finite");
  }
  engine_->reset(s.physics);
  rng_.set_state(s.rng);
  start_ = s.start;
  steps_ = s.steps;
  last_unheld_step_ = s.last_unheld_step;
  done_ = s.done;
  obs_ = s.observation;
}

double CartPoleTask::track_origin() const {
  return params_.track == Track::Relative ? start_.x : 0.0;
}

double wrap_angle(double theta) { return std::remainder(theta, kTwoPi); }

double CartPoleTask::pole_angle(const sim::CartPoleState& s) const {
  return params_.free_joint ? wrap_angle(s.theta) : s.theta;
}

void CartPoleTask::observe(const sim::CartPoleState& s) {
  code_->observe(ObservationInput{s, track_origin(), pole_angle(s), rng_}, obs_);
}

double CartPoleTask::step_reward(const sim::CartPoleState& s) const {
  return params_.reward == RewardKind::CosTheta ? std::cos(s.theta) * dt_ : params_.reward_step;
}

StepResult CartPoleTask::step(std::span<const double> action) {
  if (done_) throw std::logic_error("CartPoleTask::step after the epoch ended; call reset()");
  if (action.size() != 1) throw std::logic_error("CartPoleTask::step expects one action value");
  const double u = action[0];
  if (!std::isfinite(u)) {
    throw RuntimeFailure("non-finite action " + num(u) + " at step " + std::to_string(steps_));
  }
  const bool force = params_.actuation == sim::Actuation::Force;
  const double input = (force ? params_.f_max : params_.a_max) * std::clamp(u, -1.0, 1.0);
  for (int k = 0; k < params_.substeps; ++k) engine_->step(params_.actuation, input, physics_h_);
  ++steps_;

  const sim::CartPoleState s = engine_->state();
  if (!sim::finite(s)) {
    throw RuntimeFailure("non-finite cart-pole state at step " + std::to_string(steps_));
  }
  StepResult r;
  const bool fell = !params_.free_joint && std::abs(s.theta) > fail_theta_rad_;
  const bool off_track = std::abs(s.x - track_origin()) > params_.fail_x;
  r.terminated = fell || off_track;
  if (fell) {
    r.failure = EpochFailure::Angle;
  } else if (off_track) {
    r.failure = EpochFailure::Track;
  }
  // A failure on the last step is a failure: the success needs the whole time balanced.
  r.truncated = !r.terminated && steps_ >= success_steps_;
  if (!(std::abs(pole_angle(s)) < hold_theta_rad_)) last_unheld_step_ = steps_;
  r.success = r.truncated && (params_.hold_s <= 0.0 || steps_ - last_unheld_step_ >= hold_steps_);
  r.reward = r.terminated ? params_.reward_fail : step_reward(s);
  done_ = r.terminated || r.truncated;
  observe(s);
  r.observation = obs_;
  return r;
}

}  // namespace cac::tasks

// The analytic environments as arrays (see vector_batch.h). Every rule here is
// tasks::CartPoleTask's for observation = scaled, in the same arithmetic and the same order of
// random draws; test_vector.py compares the two bit for bit over many configurations.
#include "python/src/vector_batch.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "base/error.h"
#include "python/src/numpy_io.h"
#include "sim/analytic_cartpole.h"
#include "tasks/cartpole/cartpole_trial.h"

namespace cac::python {

namespace {
// As tasks/cartpole/cartpole_task.cpp converts degrees.
constexpr double kDegToRad = std::numbers::pi / 180.0;
}  // namespace

bool AnalyticBatch::supports(const tasks::CartPoleTaskParams& p) {
  return p.engine == sim::Engine::Analytic && p.observation == tasks::Observation::Scaled;
}

AnalyticBatch::AnalyticBatch(std::size_t n, const tasks::CartPoleTaskParams& params, double dt)
    : params_(params),
      dt_(dt),
      physics_h_(0.0),
      success_steps_(0),
      fail_theta_rad_(params.fail_theta_deg * kDegToRad),
      input_max_(params.actuation == sim::Actuation::Force ? params.f_max : params.a_max),
      dim_(0) {
  // One task of the configuration validates it and gives the derived step counts.
  const tasks::CartPoleTask probe(params_, dt_);
  physics_h_ = dt_ / params_.substeps;
  success_steps_ = probe.success_steps();
  dim_ = probe.observation_dim();
  for (auto* v : {&x_, &x_dot_, &theta_, &theta_dot_, &start_x_, &input_}) v->assign(n, 0.0);
  steps_.assign(n, 0);
  rng_.assign(n, Rng());
  root_.assign(n, 0);
  episode_.assign(n, 0);
  seeded_.assign(n, 0);
  done_.assign(n, 1);
}

double AnalyticBatch::origin(std::size_t i) const {
  return params_.track == tasks::Track::Relative ? start_x_[i] : 0.0;
}

// CartPoleTask::observe for the scaled observation.
void AnalyticBatch::observe(std::size_t i, double* obs) {
  const auto& p = params_;
  int k = 0;
  if (p.observe_cart) {
    obs[k++] = (x_[i] - origin(i)) / p.x_scale;
    obs[k++] = x_dot_[i] / p.x_dot_scale;
  }
  obs[k++] = theta_[i] / p.theta_scale;
  obs[k++] = theta_dot_[i] / p.theta_dot_scale;
  if (p.obs_noise_std > 0.0) {
    for (int j = 0; j < dim_; ++j) obs[j] += p.obs_noise_std * rng_[i].normal();
  }
}

// EnvCore::reset, then CartPoleTask::reset and reset_to.
void AnalyticBatch::reset(std::size_t i, std::optional<std::uint64_t> seed, double* obs) {
  if (seed) {
    root_[i] = *seed;
    seeded_[i] = 1;
    episode_[i] = 0;
  } else if (seeded_[i] == 0) {
    root_[i] = entropy_seed();
    seeded_[i] = 1;
  }
  ++episode_[i];
  done_[i] = 0;
  Rng& rng = rng_[i];
  rng.reseed(tasks::epoch_seed(root_[i], episode_[i]));
  const auto& p = params_;
  // Draw order is CartPoleTask::reset's: theta, x, x_dot, theta_dot.
  const double th = p.init_theta_deg * kDegToRad;
  theta_[i] = p.init_theta_mean_deg * kDegToRad + rng.uniform(-th, th);
  x_[i] = rng.uniform(-p.init_x, p.init_x);
  x_dot_[i] = rng.uniform(-p.init_x_dot, p.init_x_dot);
  theta_dot_[i] = rng.uniform(-p.init_theta_dot, p.init_theta_dot);
  start_x_[i] = x_[i];
  steps_[i] = 0;
  observe(i, obs);
}

void AnalyticBatch::step(std::size_t begin, std::size_t end, const double* actions,
                         const StepOutputs& out) {
  const auto& p = params_;
  const std::size_t n = end - begin;
  for (std::size_t i = begin; i < end; ++i) {
    // An environment about to restart moves with no input; its state is replaced below.
    input_[i] = done_[i] != 0 ? 0.0 : input_max_ * std::clamp(actions[i], -1.0, 1.0);
  }
  const sim::CartPoleArrays arrays{
      std::span(x_).subspan(begin, n), std::span(x_dot_).subspan(begin, n),
      std::span(theta_).subspan(begin, n), std::span(theta_dot_).subspan(begin, n)};
  const std::span<const double> input = std::span(input_).subspan(begin, n);
  for (int k = 0; k < p.substeps; ++k) {
    sim::step_analytic(p.physics, p.integrator, p.actuation, physics_h_, arrays, input);
  }
  const int dim = dim_;
  for (std::size_t i = begin; i < end; ++i) {
    double* obs = out.obs + i * static_cast<std::size_t>(dim);
    if (done_[i] != 0) {
      reset(i, std::nullopt, obs);
      out.rewards[i] = 0.0;
      out.terminated[i] = false;
      out.truncated[i] = false;
      continue;
    }
    const long long steps = ++steps_[i];
    if (!sim::finite({x_[i], x_dot_[i], theta_[i], theta_dot_[i]})) {
      throw RuntimeFailure("non-finite cart-pole state at step " + std::to_string(steps));
    }
    // CartPoleTask::step's rules, in its order.
    const bool fell = !p.free_joint && std::abs(theta_[i]) > fail_theta_rad_;
    const bool off_track = std::abs(x_[i] - origin(i)) > p.fail_x;
    const bool terminated = fell || off_track;
    const bool truncated = !terminated && steps >= success_steps_;
    if (terminated) {
      out.rewards[i] = p.reward_fail;
    } else {
      out.rewards[i] =
          p.reward == tasks::RewardKind::CosTheta ? std::cos(theta_[i]) * dt_ : p.reward_step;
    }
    out.terminated[i] = terminated;
    out.truncated[i] = truncated;
    done_[i] = terminated || truncated ? 1 : 0;
    observe(i, obs);
  }
}

}  // namespace cac::python

// The analytic environments as arrays (see vector_batch.h). Every rule here is
// tasks::CartPoleTask's for observation = scaled, in the same arithmetic and the same order of
// random draws; test_vector.py compares the two bit for bit over many configurations.
#include "vector_batch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "cac/base/error.h"
#include "cac/sim/analytic_cartpole.h"
#include "numpy_io.h"

namespace cac::python {

namespace {
// As tasks/cartpole/cartpole_task.cpp converts degrees.
constexpr double kDegToRad = std::numbers::pi / 180.0;
}  // namespace

bool AnalyticBatch::supports(const tasks::CartPoleTaskParams& p) {
  return p.engine == sim::Engine::Analytic && p.observation.name() == "scaled";
}

AnalyticBatch::AnalyticBatch(std::size_t n, const tasks::CartPoleTaskParams& params, double dt,
                             Precision precision, Simd simd)
    : params_(params),
      dt_(dt),
      physics_h_(0.0),
      success_steps_(0),
      fail_theta_rad_(params.fail_theta_deg * kDegToRad),
      input_max_(params.actuation == sim::Actuation::Force ? params.f_max : params.a_max),
      dim_(0),
      precision_(precision),
      simd_(simd) {
  // One task of the configuration validates it and gives the derived step counts.
  const tasks::CartPoleTask probe(params_, dt_);
  physics_h_ = dt_ / params_.substeps;
  success_steps_ = probe.success_steps();
  dim_ = probe.observation_dim();
  const auto& q = params_;
  // As reset() converts them.
  draws_ = {q.init_theta_mean_deg * kDegToRad,
            q.init_theta_deg * kDegToRad,
            q.init_x,
            q.init_x_dot,
            q.init_theta_dot,
            q.observe_cart,
            q.track == tasks::Track::Relative,
            q.x_scale,
            q.x_dot_scale,
            q.theta_scale,
            q.theta_dot_scale};
  // An episode starts within |theta_mean| + theta_range (half the polynomial's range: a
  // margin for the draw's roundings).
  starts_far_ = !(std::abs(draws_.theta_mean) + draws_.theta_range <= sim::fast::kSinCosMaxArg / 2);
  if (precision_ == Precision::Fast) {
    if (params_.integrator == sim::Integrator::RK4) {
      throw UsageError(
          "precision: 'fast' steps the Euler integrators (euler, semi-implicit); rk4 has no "
          "fast loop: use precision='exact'");
    }
    const auto& p = params_;
    fast_ = FastTask{sim::fast::Coefficients::of(p.physics),
                     physics_h_,
                     input_max_,
                     p.integrator == sim::Integrator::SemiImplicitEuler,
                     p.actuation == sim::Actuation::Force,
                     p.observe_cart,
                     p.track == tasks::Track::Relative,
                     p.free_joint ? std::numeric_limits<double>::infinity() : fail_theta_rad_,
                     p.fail_x,
                     static_cast<double>(success_steps_),
                     p.reward_fail,
                     p.reward_step,
                     1.0 / p.x_scale,
                     1.0 / p.x_dot_scale,
                     1.0 / p.theta_scale,
                     1.0 / p.theta_dot_scale};
  }
  for (auto* v : {&x_, &x_dot_, &theta_, &theta_dot_, &start_x_, &input_}) v->assign(n, 0.0);
  restart_.assign(n, 0.0);
  steps_.assign(n, 0.0);
  ended_.assign(n, 2.0);  // as if every episode had ended: the first step restarts
  prefix_.assign(n, 0);
  episode_.assign(n, 0);
  seeded_.assign(n, 0);
  unseeded_ = n;
  rng_.assign(n, Rng());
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
  if (p.obs_noise_std > 0.0) add_noise(i, obs);
}

void AnalyticBatch::add_noise(std::size_t i, double* obs) {
  for (int j = 0; j < dim_; ++j) obs[j] += params_.obs_noise_std * rng_[i].normal();
}

// EnvCore::reset, then CartPoleTask::reset and reset_to.
void AnalyticBatch::reset(std::size_t i, std::optional<std::uint64_t> seed, double* obs) {
  if (seed || seeded_[i] == 0) {
    prefix_[i] = epoch_prefix(seed ? *seed : entropy_seed());
    unseeded_ -= seeded_[i] == 0 ? 1 : 0;
    seeded_[i] = 1;
  }
  if (seed) episode_[i] = 0;
  ++episode_[i];
  ended_[i] = 0.0;
  Rng& rng = rng_[i];
  rng.reseed(epoch_seed_of(prefix_[i], episode_[i]));
  const auto& p = params_;
  // Draw order is CartPoleTask::reset's: theta, x, x_dot, theta_dot.
  const double th = p.init_theta_deg * kDegToRad;
  theta_[i] = p.init_theta_mean_deg * kDegToRad + rng.uniform(-th, th);
  x_[i] = rng.uniform(-p.init_x, p.init_x);
  x_dot_[i] = rng.uniform(-p.init_x_dot, p.init_x_dot);
  theta_dot_[i] = rng.uniform(-p.init_theta_dot, p.init_theta_dot);
  start_x_[i] = x_[i];
  steps_[i] = 0.0;
  observe(i, obs);
}

namespace {

// What the rules pass needs of the task, by value (nothing for the compiler to reload).
struct Rules {
  double fail_theta_rad;  // +inf with a free joint: no angle failure
  double fail_x;
  double success_steps;
  double reward_fail;
  double reward_step;
  double x_scale;
  double x_dot_scale;
  double theta_scale;
  double theta_dot_scale;
};

// CartPoleTask::step's rules after the physics, for every environment of [0, m) as if none
// restarted (the caller then replaces those that do): the step count, failure, time-out (ended
// 1 and 2), the constant reward and the observation without noise. Only doubles, no call and no
// branch, restrict pointers: the compiler vectorizes it (counts are whole numbers far below
// 2^53, exact in a double). Returns false if a state that moved (restart 0) is not finite.
template <bool kObserveCart, bool kRelative>
bool rules_pass(const Rules r, std::size_t m, const double* __restrict x,
                const double* __restrict x_dot, const double* __restrict theta,
                const double* __restrict theta_dot, const double* __restrict start_x,
                const double* __restrict restart, double* __restrict steps,
                double* __restrict ended, double* __restrict obs, double* __restrict rewards) {
  constexpr std::size_t kDim = kObserveCart ? 4 : 2;
  double not_finite = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    const double count = steps[i] + 1.0;
    steps[i] = count;
    // NaN exactly when one of the four is infinite or NaN.
    const double probe = x[i] * 0.0 + x_dot[i] * 0.0 + theta[i] * 0.0 + theta_dot[i] * 0.0;
    not_finite += restart[i] == 0.0 && probe != probe ? 1.0 : 0.0;
    const double origin = kRelative ? start_x[i] : 0.0;
    const bool failed = std::abs(theta[i]) > r.fail_theta_rad || std::abs(x[i] - origin) > r.fail_x;
    const bool timed_out = !failed && count >= r.success_steps;
    rewards[i] = failed ? r.reward_fail : r.reward_step;
    ended[i] = failed ? 1.0 : (timed_out ? 2.0 : 0.0);
    double* o = obs + i * kDim;
    if constexpr (kObserveCart) {
      o[0] = (x[i] - origin) / r.x_scale;
      o[1] = x_dot[i] / r.x_dot_scale;
    }
    o[kDim - 2] = theta[i] / r.theta_scale;
    o[kDim - 1] = theta_dot[i] / r.theta_dot_scale;
  }
  return not_finite == 0.0;
}

using RulesPass = bool (*)(Rules, std::size_t, const double*, const double*, const double*,
                           const double*, const double*, const double*, double*, double*, double*,
                           double*);

RulesPass rules_pass_for(bool observe_cart, bool relative) {
  if (observe_cart) return relative ? rules_pass<true, true> : rules_pass<true, false>;
  return relative ? rules_pass<false, true> : rules_pass<false, false>;
}

}  // namespace

void AnalyticBatch::step(std::size_t begin, std::size_t end, const double* actions,
                         const StepOutputs& out) {
  if (precision_ == Precision::Exact) {
    step_exact(begin, end, actions, out);
  } else {
    step_fast(begin, end, actions, out);
  }
  finish(begin, end, out);
}

void AnalyticBatch::step_fast(std::size_t begin, std::size_t end, const double* actions,
                              const StepOutputs& out) {
  const auto dim = static_cast<std::size_t>(dim_);
  const FastBlock b{end - begin,
                    &x_[begin],
                    &x_dot_[begin],
                    &theta_[begin],
                    &theta_dot_[begin],
                    &start_x_[begin],
                    actions + begin,
                    &steps_[begin],
                    &ended_[begin],
                    &restart_[begin],
                    out.obs + begin * dim,
                    out.rewards + begin,
                    out.terminated + begin,
                    out.truncated + begin};
  const FastResult r = fast_step(simd_, fast_, params_.substeps, b, far_now_);
  if (r.far) far_next_.store(true, std::memory_order_relaxed);
  if (r.not_finite) throw_not_finite(begin, end);
}

void AnalyticBatch::throw_not_finite(std::size_t begin, std::size_t end) const {
  for (std::size_t i = begin; i < end; ++i) {
    if (restart_[i] == 0.0 && !sim::finite({x_[i], x_dot_[i], theta_[i], theta_dot_[i]})) {
      throw RuntimeFailure("non-finite cart-pole state at step " +
                           std::to_string(static_cast<long long>(steps_[i])));
    }
  }
}

void AnalyticBatch::step_exact(std::size_t begin, std::size_t end, const double* actions,
                               const StepOutputs& out) {
  const auto& p = params_;
  const std::size_t n = end - begin;
  for (std::size_t i = begin; i < end; ++i) {
    restart_[i] = ended_[i] != 0.0 ? 1.0 : 0.0;
    // An environment about to restart moves with no input; its state is replaced below.
    input_[i] = ended_[i] != 0.0 ? 0.0 : input_max_ * std::clamp(actions[i], -1.0, 1.0);
  }
  const sim::CartPoleArrays arrays{
      std::span(x_).subspan(begin, n), std::span(x_dot_).subspan(begin, n),
      std::span(theta_).subspan(begin, n), std::span(theta_dot_).subspan(begin, n)};
  const std::span<const double> input = std::span(input_).subspan(begin, n);
  for (int k = 0; k < p.substeps; ++k) {
    sim::step_analytic(p.physics, p.integrator, p.actuation, physics_h_, arrays, input);
  }
  const Rules rules{p.free_joint ? std::numeric_limits<double>::infinity() : fail_theta_rad_,
                    p.fail_x,
                    static_cast<double>(success_steps_),
                    p.reward_fail,
                    p.reward_step,
                    p.x_scale,
                    p.x_dot_scale,
                    p.theta_scale,
                    p.theta_dot_scale};
  const auto dim = static_cast<std::size_t>(dim_);
  const bool finite = rules_pass_for(p.observe_cart, p.track == tasks::Track::Relative)(
      rules, n, &x_[begin], &x_dot_[begin], &theta_[begin], &theta_dot_[begin], &start_x_[begin],
      &restart_[begin], &steps_[begin], &ended_[begin], out.obs + begin * dim, out.rewards + begin);
  if (!finite) throw_not_finite(begin, end);
  // The flags as bools.
  for (std::size_t i = begin; i < end; ++i) {
    out.terminated[i] = ended_[i] == 1.0;
    out.truncated[i] = ended_[i] == 2.0;
  }
}

}  // namespace cac::python

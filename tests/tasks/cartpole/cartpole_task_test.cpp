// Tests of the cart-pole task: start ranges, observation, actuation, failure thresholds
// (angle, 2.4 m from the cart's own start), the 10 s truncation and determinism.
#include "cac/tasks/cartpole/cartpole_task.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "cac/base/error.h"
#include "cac/base/params.h"
#include "cac/tasks/cartpole/cartpole_rbf.h"

namespace cac::tasks {
namespace {

constexpr double kDt = 0.01;
constexpr double kDeg = std::numbers::pi / 180.0;

CartPoleTaskParams noiseless() {
  CartPoleTaskParams p;
  p.obs_noise_std = 0.0;
  return p;
}

// Runs with a constant action until the epoch ends or `limit` steps; returns the last result.
StepResult run_constant(CartPoleTask& task, double u, long long limit = 100000) {
  const std::array<double, 1> a{u};
  StepResult r;
  for (long long i = 0; i < limit; ++i) {
    r = task.step(a);
    if (r.terminated || r.truncated) break;
  }
  return r;
}

TEST(CartPoleTask, StartStateIsUniformInThePaperRanges) {
  CartPoleTask task(noiseless(), kDt);
  double max_th = 0, max_x = 0, max_xd = 0, max_thd = 0;
  double sum_x = 0;
  constexpr int kResets = 2000;
  for (int i = 0; i < kResets; ++i) {
    task.reset(static_cast<std::uint64_t>(i));
    const auto s = task.start_state();
    EXPECT_LE(std::abs(s.theta), 1.0 * kDeg);
    EXPECT_LE(std::abs(s.x), 0.8);
    EXPECT_LE(std::abs(s.x_dot), 0.01);
    EXPECT_LE(std::abs(s.theta_dot), 0.01);
    max_th = std::max(max_th, std::abs(s.theta));
    max_x = std::max(max_x, std::abs(s.x));
    max_xd = std::max(max_xd, std::abs(s.x_dot));
    max_thd = std::max(max_thd, std::abs(s.theta_dot));
    sum_x += s.x;
  }
  // Uniform over the whole range: the extremes are approached, the mean is near zero.
  EXPECT_GT(max_th, 0.99 * kDeg);
  EXPECT_GT(max_x, 0.79);
  EXPECT_GT(max_xd, 0.0099);
  EXPECT_GT(max_thd, 0.0099);
  EXPECT_LT(std::abs(sum_x / kResets), 0.05);
}

TEST(CartPoleTask, ResetIsAFunctionOfTheSeed) {
  CartPoleTaskParams p;  // with input noise
  CartPoleTask a(p, kDt), b(p, kDt);
  const auto oa = a.reset(42);
  const std::vector<double> first(oa.begin(), oa.end());
  b.reset(7);
  const auto ob = b.reset(42);
  EXPECT_EQ(first, std::vector<double>(ob.begin(), ob.end()));
  const std::array<double, 1> u{0.02};
  for (int i = 0; i < 20; ++i) {
    const auto ra = a.step(u);
    const auto rb = b.step(u);
    ASSERT_EQ(std::vector<double>(ra.observation.begin(), ra.observation.end()),
              std::vector<double>(rb.observation.begin(), rb.observation.end()));
    ASSERT_FALSE(ra.terminated || ra.truncated);
  }
}

TEST(CartPoleTask, ObservationIsScaledAngleAndRate) {
  CartPoleTaskParams p = noiseless();
  CartPoleTask task(p, kDt);
  const auto obs = task.reset_to({0.5, 0.2, 0.06, -0.3});
  ASSERT_EQ(obs.size(), 2u);
  EXPECT_DOUBLE_EQ(obs[0], 0.06 / p.theta_scale);
  EXPECT_DOUBLE_EQ(obs[1], -0.3 / p.theta_dot_scale);

  p.observe_cart = true;
  CartPoleTask full(p, kDt);
  const auto o4 = full.reset_to({0.5, 0.2, 0.06, -0.3});
  ASSERT_EQ(o4.size(), 4u);
  EXPECT_DOUBLE_EQ(o4[0], 0.0);  // position relative to the epoch's start
  EXPECT_DOUBLE_EQ(o4[1], 0.2 / p.x_dot_scale);
  EXPECT_DOUBLE_EQ(o4[2], 0.06 / p.theta_scale);
}

TEST(CartPoleTask, InputNoiseHasTheConfiguredSpread) {
  CartPoleTaskParams p;
  CartPoleTask task(p, kDt);
  double sum = 0, sum2 = 0;
  constexpr int kN = 4000;
  for (int i = 0; i < kN; ++i) {
    const double o = task.reset_to({})[0];  // upright at rest: the observation is pure noise
    sum += o;
    sum2 += o * o;
  }
  const double sd = std::sqrt(sum2 / kN - (sum / kN) * (sum / kN));
  EXPECT_NEAR(sd, p.obs_noise_std, 0.1 * p.obs_noise_std);
}

TEST(CartPoleTask, ActionIsAClampedCartAcceleration) {
  CartPoleTaskParams p = noiseless();
  CartPoleTask task(p, kDt);
  task.reset_to({});
  const std::array<double, 1> push{5.0};  // clamped to +1
  task.step(push);
  EXPECT_NEAR(task.state().x_dot, p.a_max * kDt, 1e-9);
  // Accelerating toward +x leans the pole back (toward -x).
  EXPECT_LT(task.state().theta_dot, 0.0);
}

TEST(CartPoleTask, FailsBeyond36Degrees) {
  CartPoleTask task(noiseless(), kDt);
  task.reset_to({0.0, 0.0, 30.0 * kDeg, 0.0});
  const StepResult r = run_constant(task, 0.0);
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.failure, EpochFailure::Angle);
  EXPECT_FALSE(r.truncated);
  EXPECT_DOUBLE_EQ(r.reward, -1.0);
  EXPECT_GT(task.state().theta, 36.0 * kDeg);
  EXPECT_LT(task.state().theta, 40.0 * kDeg);  // the first step beyond the threshold
}

// An upright pole on a coasting cart stays upright; the cart fails only 2.4 m from its own
// start, not at 2.4 m from the track's centre.
TEST(CartPoleTask, FailsAt24MetresFromItsOwnStart) {
  for (double dir : {1.0, -1.0}) {
    CartPoleTask task(noiseless(), kDt);
    task.reset_to({0.8 * dir, 1.0 * dir, 0.0, 0.0});
    const StepResult r = run_constant(task, 0.0);
    ASSERT_TRUE(r.terminated) << "dir " << dir;
    EXPECT_EQ(r.failure, EpochFailure::Track) << "dir " << dir;
    const double travelled = std::abs(task.state().x - 0.8 * dir);
    EXPECT_GT(travelled, 2.4);
    EXPECT_LT(travelled, 2.4 + 1.0 * kDt + 1e-9);
    EXPECT_GT(std::abs(task.state().x), 3.2 - 1e-9);
  }
}

TEST(CartPoleTask, TenSecondsBalancedIsATruncatedSuccess) {
  CartPoleTask task(noiseless(), kDt);
  task.reset_to({});
  const StepResult r = run_constant(task, 0.0);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_EQ(r.failure, EpochFailure::None);
  EXPECT_DOUBLE_EQ(r.reward, 0.0);
  EXPECT_EQ(task.steps(), 1001);  // "more than 10 s"
  EXPECT_GT(task.balanced_s(), 10.0);
  EXPECT_THROW(task.step(std::array<double, 1>{0.0}), std::logic_error);
}

TEST(CartPoleTask, SuccessStepCountExceedsTheLimit) {
  EXPECT_EQ(success_steps_for(10.0, 0.01), 1001);
  EXPECT_EQ(success_steps_for(10.0, 0.02), 501);
  EXPECT_EQ(success_steps_for(10.0, 0.005), 2001);
  EXPECT_EQ(success_steps_for(10.0, 0.0025), 4001);
  EXPECT_EQ(success_steps_for(10.0, 0.03), 334);
  EXPECT_EQ(success_steps_for(10.0, 0.04), 251);
}

TEST(CartPoleTask, SubstepsSplitTheControlStep) {
  CartPoleTaskParams p = noiseless();
  p.engine = sim::Engine::Analytic;
  CartPoleTask fine(p, kDt);
  p.substeps = 2;
  CartPoleTask coarse(p, 2 * kDt);
  const sim::CartPoleState s0{0.1, 0.0, 0.05, 0.1};
  fine.reset_to(s0);
  coarse.reset_to(s0);
  const std::array<double, 1> u{0.4};
  fine.step(u);
  fine.step(u);
  coarse.step(u);
  EXPECT_NEAR(fine.state().theta, coarse.state().theta, 1e-15);
  EXPECT_NEAR(fine.state().x, coarse.state().x, 1e-15);
}

TEST(CartPoleTask, NonFiniteActionIsARuntimeFailure) {
  CartPoleTask task(noiseless(), kDt);
  task.reset_to({});
  EXPECT_THROW(task.step(std::array<double, 1>{std::nan("")}), RuntimeFailure);
}

TEST(CartPoleTask, InvalidParametersAreUsageErrors) {
  auto bad = [](auto edit) {
    CartPoleTaskParams p;
    edit(p);
    return p;
  };
  EXPECT_THROW(bad([](auto& p) { p.a_max = 0; }).validate(), UsageError);
  EXPECT_THROW(bad([](auto& p) { p.substeps = 0; }).validate(), UsageError);
  EXPECT_THROW(bad([](auto& p) { p.fail_theta_deg = 200; }).validate(), UsageError);
  EXPECT_THROW(bad([](auto& p) { p.obs_noise_std = -1; }).validate(), UsageError);
  EXPECT_THROW(bad([](auto& p) { p.physics.pole_mass = 0; }).validate(), UsageError);
  EXPECT_THROW(CartPoleTask(CartPoleTaskParams{}, 0.0), UsageError);
  EXPECT_THROW(CartPoleTask(CartPoleTaskParams{}, std::nan("")), UsageError);
}

TEST(CartPoleTask, ParametersHaveKeys) {
  CartPoleTaskParams p;
  set_param(p, "a_max", "5");
  set_param(p, "physics.pole_mass", "0.2");
  EXPECT_EQ(p.a_max, 5.0);
  EXPECT_EQ(p.physics.pole_mass, 0.2);
  EXPECT_THROW(set_param(p, "physics.nope", "1"), UsageError);
  CartPoleTaskParams q;
  params_from_json(q, params_to_json(p));
  EXPECT_EQ(q.a_max, 5.0);
  EXPECT_EQ(q.physics.pole_mass, 0.2);
}

TEST(CartPoleTask, EngineAndIntegratorAreReadByName) {
  CartPoleTaskParams p;
  set_param(p, "engine", "analytic");
  set_param(p, "integrator", "rk4");
  EXPECT_EQ(p.engine, sim::Engine::Analytic);
  EXPECT_EQ(p.integrator, sim::Integrator::RK4);
  const nlohmann::json j = params_to_json(p);
  EXPECT_EQ(j.at("engine"), "analytic");
  EXPECT_EQ(j.at("integrator"), "rk4");
  // The messages of the string-typed version, word for word (the CLI contract).
  const auto message = [&](const char* key, const char* value) {
    try {
      set_param(p, key, value);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("engine", "ode"), "engine: unknown engine 'ode' (bullet | analytic)");
  EXPECT_EQ(message("integrator", "leapfrog"),
            "unknown integrator 'leapfrog' (expected semi-implicit, euler or rk4)");
}

// ---- the 1983 features: force actuation, absolute track, step-count success, boxes ----

TEST(CartPoleTask, ForceActuationPushesTheCartByFMax) {
  CartPoleTaskParams p = noiseless();
  p.actuation = sim::Actuation::Force;
  p.engine = sim::Engine::Analytic;
  p.physics.cart_friction = 0.0;
  p.physics.pole_friction = 0.0;
  CartPoleTask task(p, kDt);
  task.reset_to({});
  task.step(std::array{5.0});  // clamped to +1: f_max on the cart
  // Upright pole at rest: x'' = F (4/3) / ((4/3) M - m) with M the total mass (closed form of
  // the classic cart-pole at theta = 0, theta_dot = 0).
  const double mp = p.physics.pole_mass;
  const double mt = p.physics.cart_mass + mp;
  const double xdd = p.f_max * (4.0 / 3.0) / ((4.0 / 3.0) * mt - mp);
  EXPECT_NEAR(task.state().x_dot / kDt, xdd, 0.02 * xdd);
}

TEST(CartPoleTask, AbsoluteTrackFailsAt24MetresFromTheCentre) {
  CartPoleTaskParams p = noiseless();
  p.track = Track::Absolute;
  CartPoleTask task(p, kDt);
  task.reset_to({0.8, 1.0, 0.0, 0.0});
  const StepResult r = run_constant(task, 0.0);
  ASSERT_TRUE(r.terminated);
  EXPECT_EQ(r.failure, EpochFailure::Track);
  EXPECT_GT(task.state().x, 2.4);
  EXPECT_LT(task.state().x, 2.4 + 1.0 * kDt + 1e-9);
}

TEST(CartPoleTask, SuccessStepsOverrideTheSuccessTime) {
  CartPoleTaskParams p = noiseless();
  p.success_steps = 7;
  CartPoleTask task(p, kDt);
  EXPECT_EQ(task.success_steps(), 7);
  task.reset_to({});
  const StepResult r = run_constant(task, 0.0);
  EXPECT_TRUE(r.truncated);
  EXPECT_EQ(task.steps(), 7);
}

TEST(CartPoleTask, BoxObservationIsOneHotOfTheStateFromTheTrackOrigin) {
  CartPoleTaskParams p = noiseless();
  set_param(p, "observation", "boxes");
  p.fail_theta_deg = 12.0;
  CartPoleTask task(p, kDt);
  ASSERT_EQ(task.observation_dim(), 162);
  // x - x_start = 0 (box 1 of 3), x_dot 0 (1), theta 0.5 deg (3 of 6), theta_dot 0 (1).
  const auto obs = task.reset_to({1.5, 0.0, 0.5 * kDeg, 0.0});
  const int expected = 1 + 3 * 1 + 9 * 3 + 54 * 1;
  for (int i = 0; i < 162; ++i) EXPECT_EQ(obs[static_cast<std::size_t>(i)], i == expected ? 1 : 0);
}

TEST(CartPoleTask, NewParametersAreValidatedAndReadByName) {
  CartPoleTaskParams p;
  apply_setting(p, "actuation=force");
  apply_setting(p, "track=absolute");
  apply_setting(p, "observation=boxes");
  EXPECT_EQ(p.actuation, sim::Actuation::Force);
  EXPECT_EQ(p.track, Track::Absolute);
  EXPECT_EQ(p.observation.name(), "boxes");
  EXPECT_THROW(apply_setting(p, "track=sideways"), UsageError);
  for (const char* bad : {"f_max=0", "success_steps=-1", "successes_to_win=0", "max_failures=-2"}) {
    CartPoleTaskParams q;
    apply_setting(q, "actuation=force");  // f_max is the force actuation's key
    apply_setting(q, bad);
    EXPECT_THROW(q.validate(), UsageError) << bad;
  }
  // The actuation and the observation decide which of their keys exist.
  CartPoleTaskParams r;
  EXPECT_THROW(apply_setting(r, "f_max=5"), UsageError);
  EXPECT_THROW(apply_setting(r, "rbf.x=4"), UsageError);
  apply_settings(r, {parse_assignment("rbf.x=4"), parse_assignment("observation=rbf")});
  EXPECT_EQ(rbf_grid(r).x, 4);
  for (const char* code : {"boxes", "trig", "rbf"}) {
    CartPoleTaskParams q;
    set_param(q, "observation", code);
    q.init_x = 2.4;  // would start outside the outer x edges
    EXPECT_THROW(q.validate(), UsageError) << code;
  }
  // Every registered code observes the task, with the dimension it says.
  for (const std::string& code : observation_parts().names()) {
    CartPoleTaskParams q;
    q.init_x = 0.1;
    set_param(q, "observation", code);
    CartPoleTask task(q, kDt);
    const auto obs = task.reset(3);
    EXPECT_EQ(static_cast<int>(obs.size()), q.observation_dim()) << code;
    for (double v : obs) EXPECT_TRUE(std::isfinite(v)) << code;
  }
}

// A snapshot taken mid-epoch, restored into a second task after the first ran on, replays the
// first task's steps bit for bit: observations (with their noise), rewards and ends; for both
// engines, and across the epoch's end and the next reset.
TEST(CartPoleTask, SnapshotRestoresTheFutureBitForBit) {
  for (const sim::Engine engine : {sim::Engine::Bullet, sim::Engine::Analytic}) {
    CartPoleTaskParams p;  // with the input noise: the generator must come back too
    p.engine = engine;
    p.observe_cart = true;
    CartPoleTask a(p, kDt);
    CartPoleTask b(p, kDt);
    a.reset(7);
    const std::array<double, 1> push{0.3};
    for (int i = 0; i < 20; ++i) a.step(push);
    const CartPoleTaskSnapshot snap = a.snapshot();
    std::vector<std::vector<double>> first;
    auto run = [&](CartPoleTask& t, std::vector<std::vector<double>>& out) {
      for (int i = 0; i < 1000; ++i) {
        const std::array<double, 1> u{std::sin(0.05 * i)};
        const StepResult r = t.step(u);
        std::vector<double> row(r.observation.begin(), r.observation.end());
        row.push_back(r.reward);
        row.push_back(r.terminated ? 1.0 : 0.0);
        out.push_back(row);
        if (r.terminated || r.truncated) t.reset(static_cast<std::uint64_t>(100 + i));
      }
    };
    run(a, first);
    b.restore(snap);
    std::vector<std::vector<double>> second;
    run(b, second);
    EXPECT_EQ(first, second) << enum_name(engine);
  }
}

TEST(CartPoleTask, SnapshotOfAnotherShapeIsAUsageError) {
  CartPoleTaskParams with_cart;
  with_cart.observe_cart = true;
  CartPoleTask a(with_cart, kDt);
  a.reset(1);
  CartPoleTask b(CartPoleTaskParams{}, kDt);
  EXPECT_THROW(b.restore(a.snapshot()), UsageError);
}

}  // namespace
}  // namespace cac::tasks

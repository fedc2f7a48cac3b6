// Tests of the swing-up task (presets/tasks/swingup.json) and its learners: hanging start, the push
// limit (a constant full push cannot lift the pole, against the closed-form bound 2 atan(a/g)), the
// free joint and the wrapped angle, the cos(theta) dt reward, the track penalty, the 20 s time-out
// and the upright hold, the presets' names, and the gated code: the task's observation is the grid
// code followed by the upright features, and fixed weights on it express the hand catch.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "../config_value.h"
#include "cac/base/error.h"
#include "cac/base/params.h"
#include "cac/base/rng.h"
#include "cac/core/actor.h"
#include "cac/core/algos/cac.h"
#include "cac/sim/cartpole_engine.h"
#include "cac/tasks/cartpole/cartpole_rbf.h"
#include "cac/tasks/presets/preset_store.h"
#include "cac/tasks/presets/run_resolver.h"

namespace cac::tasks {
namespace {

constexpr double kDt = 0.01;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

CartPoleTaskParams swingup() {
  TrainConfig cfg;
  apply_keys(cfg, PresetStore::shipped().task("swingup").set, "swingup");
  return cfg.task;
}

// The largest cart acceleration of the task [m/s^2]. Read on first use, not by a static
// initializer: under ctest each test case is a process of its own, and loading the preset
// store before main() cost every tasks_tests case its time (2.2 s of 2.4 under ASan).
double swingup_accel() {
  static const double kAccel = swingup().a_max;
  return kAccel;
}

StepResult step(CartPoleTask& task, double u) {
  const std::array<double, 1> a{u};
  return task.step(a);
}

TEST(Swingup, StartsHangingWithSmallOffsets) {
  CartPoleTask task(swingup(), kDt);
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    task.reset(seed);
    EXPECT_LE(std::abs(task.start_state().theta - kPi), 5.0 * kDeg);
    EXPECT_LE(std::abs(task.start_state().x), 0.1);
  }
}

// In the cart's frame the pole under a constant acceleration a is a pendulum in the field
// (-a, -g), released at rest atan(a/g) from its bottom: it never swings more than 2 atan(a/g)
// from hanging, which is below 90 deg since a_max < g. Semi-implicit Euler loses energy
// (docs/physics.md), so the simulated swing stays within the bound too; 6 s are 3 periods.
TEST(Swingup, ConstantFullPushCannotLiftThePole) {
  const CartPoleTaskParams t = swingup();
  ASSERT_LT(t.a_max, t.physics.gravity);
  const double bound = 2.0 * std::atan(t.a_max / t.physics.gravity);
  ASSERT_LT(bound, 90.0 * kDeg);
  for (const sim::Engine e : {sim::Engine::Bullet, sim::Engine::Analytic}) {
    for (const double sign : {1.0, -1.0}) {
      auto engine = sim::make_engine(e, sim::Integrator::SemiImplicitEuler, t.physics);
      engine->reset({0.0, 0.0, kPi, 0.0});
      double max_swing = 0.0;
      for (int i = 0; i < 600; ++i) {
        engine->step_acceleration(sign * t.a_max, kDt);
        max_swing = std::max(max_swing, std::abs(wrap_angle(engine->state().theta - kPi)));
      }
      EXPECT_LE(max_swing, bound + 1e-3);
      EXPECT_GT(max_swing, 0.9 * bound);  // the bound is reached, not merely respected
    }
  }
}

// The same through the task: the cart reaches the track end with the pole still below.
TEST(Swingup, FullPushEndsAtTheTrackWithThePenalty) {
  CartPoleTask task(swingup(), kDt);
  task.reset_to({0.0, 0.0, kPi, 0.0});
  StepResult r;
  double min_dist_to_up = kPi;
  do {
    r = step(task, 1.0);
    min_dist_to_up = std::min(min_dist_to_up, std::abs(wrap_angle(task.state().theta)));
  } while (!r.terminated && !r.truncated);
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.success);
  EXPECT_GT(task.state().x, 2.4);
  EXPECT_DOUBLE_EQ(r.reward, -2.0);
  EXPECT_GT(min_dist_to_up, 90.0 * kDeg);
}

// A spinning pole never fails on its angle, and the observation sees the wrapped angle.
TEST(Swingup, FreeJointSpinsAndTheObservationWraps) {
  CartPoleTaskParams p = swingup();
  set_param(p, "observation", "trig");
  CartPoleTask task(p, kDt);
  task.reset_to({0.0, 0.0, 0.0, 12.0});
  for (int i = 0; i < 300; ++i) {
    const StepResult r = step(task, 0.0);  // zero acceleration: the cart stays put
    ASSERT_FALSE(r.terminated);
    const auto s = task.state();
    ASSERT_EQ(r.observation.size(), 5U);
    EXPECT_NEAR(r.observation[2], std::sin(s.theta), 1e-12);
    EXPECT_NEAR(r.observation[3], std::cos(s.theta), 1e-12);
    EXPECT_NEAR(r.observation[4], s.theta_dot / p.theta_dot_scale, 1e-12);
  }
  EXPECT_GT(task.state().theta, 4 * kPi);  // more than two turns
}

TEST(Swingup, RbfObservationIsPeriodicInTheAngle) {
  CartPoleTask task(swingup(), kDt);
  const auto a = task.reset_to({0.3, -0.2, 0.7, 1.5});
  const std::vector<double> first(a.begin(), a.end());
  const auto b = task.reset_to({0.3, -0.2, 0.7 + 6 * kPi, 1.5});
  ASSERT_EQ(first.size(), b.size());
  EXPECT_EQ(static_cast<int>(first.size()), swingup().observation_dim());
  for (std::size_t k = 0; k < first.size(); ++k) EXPECT_NEAR(first[k], b[k], 1e-12);
  EXPECT_NEAR(std::accumulate(first.begin(), first.end(), 0.0), 1.0, 1e-12);
}

TEST(Swingup, RewardIsCosThetaPerSecond) {
  CartPoleTask task(swingup(), kDt);
  task.reset_to({0.0, 0.0, 2.0, 0.5});
  for (int i = 0; i < 50; ++i) {
    const StepResult r = step(task, 0.3);
    EXPECT_DOUBLE_EQ(r.reward, std::cos(task.state().theta) * kDt);
  }
}

// Held exactly upright (the equilibrium) for the whole 20 s: a success; hanging: a time-out
// that is no success. Both end by truncation after 20 s.
TEST(Swingup, TimeOutAfter20SecondsSucceedsOnlyUpright) {
  for (const double theta : {0.0, kPi}) {
    CartPoleTask task(swingup(), kDt);
    task.reset_to({0.0, 0.0, theta, 0.0});
    StepResult r;
    do {
      r = step(task, 0.0);
    } while (!r.terminated && !r.truncated);
    EXPECT_TRUE(r.truncated);
    EXPECT_EQ(task.steps(), 2001);  // the first step count beyond 20 s
    EXPECT_EQ(r.success, theta == 0.0);
  }
}

// A cart accelerating at g tan(theta0) holds the pole at theta0 exactly (the prescribed-
// acceleration equation has theta'' = 0 there): just inside the 12 deg upright band it is a
// success, just outside it is not.
TEST(Swingup, HoldNeedsTheWrappedAngleInsideTheBand) {
  for (const double deg : {11.9, 12.1}) {
    CartPoleTaskParams p = swingup();
    p.fail_x = 1e6;  // the accelerating cart would leave the 2.4 m track
    CartPoleTask task(p, kDt);
    const double th = deg * kDeg + 2 * kPi;  // one turn further: the same pole position
    task.reset_to({0.0, 0.0, th, 0.0});
    const double u = p.physics.gravity * std::tan(th) / p.a_max;
    StepResult r;
    do {
      r = step(task, u);
    } while (!r.terminated && !r.truncated);
    EXPECT_TRUE(r.truncated);
    EXPECT_EQ(r.success, deg < 12.0) << deg;
  }
}

// The linear catch: a = -K (x, x_dot, wrapped theta, theta_dot) [m/s^2], gains by pole
// placement at -2, -2.5, -6, -7 1/s on the linearized prescribed-acceleration model (computed
// offline).
constexpr std::array<double, 4> kCatchGain{-14.2857, -17.2789, -89.6571, -23.1859};

double catch_accel(const sim::CartPoleState& s) {
  return -(kCatchGain[0] * s.x + kCatchGain[1] * s.x_dot + kCatchGain[2] * wrap_angle(s.theta) +
           kCatchGain[3] * s.theta_dot);
}

// The task is solvable under its limits: energy pumping (Astrom & Furuta 2000) with a cart-
// centring term, then the linear catch near the top, swings the pole up within a few seconds
// and holds it on the track: a successful episode.
double pump_and_catch(const sim::CartPoleState& s) {
  constexpr double kC = 1.5;  // 3 / (4 l) [1/m]
  constexpr double kG = 9.8;
  constexpr double kPumpGain = 0.3;     // [1/(rad/s)^2] full push at |E| >= 3.3
  constexpr double kCentre = 2.0;       // [1/s^2], [1/s] on x and x_dot
  constexpr double kCatchAngle = 0.5;   // [rad]
  constexpr double kCatchEnergy = 8.0;  // [(rad/s)^2]
  const double w = wrap_angle(s.theta);
  const double energy = 0.5 * s.theta_dot * s.theta_dot + kC * kG * (std::cos(s.theta) - 1.0);
  double a = 0.0;
  if (std::abs(w) < kCatchAngle && std::abs(energy) < kCatchEnergy) {
    a = catch_accel(s);
  } else {
    const double push = std::cos(s.theta) * s.theta_dot >= 0.0 ? -1.0 : 1.0;
    a = push * swingup_accel() * std::min(1.0, kPumpGain * std::abs(energy)) - kCentre * s.x -
        kCentre * s.x_dot;
  }
  return std::clamp(a / swingup_accel(), -1.0, 1.0);
}

TEST(Swingup, AHandControllerSwingsUpAndHolds) {
  CartPoleTask task(swingup(), kDt);
  task.reset(1);
  StepResult r;
  do {
    r = step(task, pump_and_catch(task.state()));
  } while (!r.terminated && !r.truncated);
  EXPECT_TRUE(r.success);
}

// The gated presets observe the grid code followed by the four upright features of the same
// (wrapped) state.
TEST(Swingup, GatedObservationIsTheGridCodeThenTheUprightFeatures) {
  const TrainConfig gated = preset("cac-swingup-gated");
  CartPoleTaskParams plain = gated.task;
  rbf_grid(plain).upright_linear = false;
  CartPoleTask a(gated.task, kDt);
  CartPoleTask b(plain, kDt);
  const sim::CartPoleState s{0.3, -0.2, 0.2 + 2 * kPi, 1.5};
  const auto oa = a.reset_to(s);
  const auto ob = b.reset_to(s);
  ASSERT_EQ(oa.size(), ob.size() + kUprightFeatures);
  for (std::size_t k = 0; k < ob.size(); ++k) EXPECT_EQ(oa[k], ob[k]);
  std::array<double, kUprightFeatures> f{};
  upright_features(rbf_grid(gated.task), gated.task.fail_x,
                   std::array{s.x, s.x_dot, 0.2, s.theta_dot}, f);
  for (int k = 0; k < kUprightFeatures; ++k) EXPECT_NEAR(oa[ob.size() + k], f[k], 1e-12);
}

// With the quadratic features as well, the observation is the gated one followed by the
// quadratic features of the same (wrapped) state.
TEST(Swingup, QuadraticObservationFollowsTheGatedOne) {
  const TrainConfig gated = preset("cac-swingup-gated");
  CartPoleTaskParams quad = gated.task;
  rbf_grid(quad).upright_quadratic = true;
  CartPoleTask a(quad, kDt);
  CartPoleTask b(gated.task, kDt);
  const sim::CartPoleState s{0.3, -0.2, -0.15 - 2 * kPi, 1.5};
  const auto oa = a.reset_to(s);
  const auto ob = b.reset_to(s);
  ASSERT_EQ(oa.size(), ob.size() + kUprightQuadraticFeatures);
  for (std::size_t k = 0; k < ob.size(); ++k) EXPECT_EQ(oa[k], ob[k]);
  std::array<double, kUprightQuadraticFeatures> f{};
  upright_quadratic_features(rbf_grid(quad), quad.fail_x,
                             std::array{s.x, s.x_dot, -0.15, s.theta_dot}, f);
  for (int k = 0; k < kUprightQuadraticFeatures; ++k) {
    EXPECT_NEAR(oa[ob.size() + k], f[k], 1e-12);
  }
}

// With the upright grid as well, the observation is the gated one followed by the upright
// grid's features of the same (wrapped) state.
TEST(Swingup, UprightGridObservationFollowsTheGatedOne) {
  const TrainConfig gated = preset("cac-swingup-gated");
  CartPoleTaskParams local = gated.task;
  rbf_grid(local).upright_grid = 9;
  CartPoleTask a(local, kDt);
  CartPoleTask b(gated.task, kDt);
  const sim::CartPoleState s{0.3, -0.2, 0.1 + 2 * kPi, -0.7};
  const auto oa = a.reset_to(s);
  const auto ob = b.reset_to(s);
  const UprightGrid grid(rbf_grid(local), local.fail_x);
  ASSERT_EQ(grid.dim(), 40);
  ASSERT_EQ(oa.size(), ob.size() + 40);
  for (std::size_t k = 0; k < ob.size(); ++k) EXPECT_EQ(oa[k], ob[k]);
  std::vector<double> f(40);
  grid.features(std::array{s.x, s.x_dot, 0.1, s.theta_dot}, f);
  for (std::size_t k = 0; k < f.size(); ++k) EXPECT_NEAR(oa[ob.size() + k], f[k], 1e-12);
}

// With the energy code as well, the observation is the one without it followed by the energy
// code of the same (wrapped) state, after the upright grid.
TEST(Swingup, EnergyObservationFollowsTheUprightGrid) {
  const TrainConfig gated = preset("cac-swingup-gated");
  CartPoleTaskParams local = gated.task;
  rbf_grid(local).upright_grid = 5;
  CartPoleTaskParams energy = local;
  rbf_grid(energy).energy = 6;
  CartPoleTask a(energy, kDt);
  CartPoleTask b(local, kDt);
  const sim::CartPoleState s{-0.4, 0.6, 2.2 - 2 * kPi, -3.1};
  const auto oa = a.reset_to(s);
  const auto ob = b.reset_to(s);
  ASSERT_EQ(oa.size(), ob.size() + 6);
  for (std::size_t k = 0; k < ob.size(); ++k) EXPECT_EQ(oa[k], ob[k]);
  const EnergyCode code(rbf_grid(energy), energy.physics.pole_half_length, energy.physics.gravity);
  std::vector<double> f(6);
  code.features(std::array{s.x, s.x_dot, 2.2, s.theta_dot}, f);
  for (std::size_t k = 0; k < f.size(); ++k) EXPECT_NEAR(oa[ob.size() + k], f[k], 1e-12);
}

// The energy code can express Astrom and Furuta's pump on the Bullet cart-pole: with weight K c_k
// theta_dot_max on the unit at centre c_k (and none elsewhere) the read-out is about
// K e theta_dot cos(theta), the push that raises the pole's energy while e < 0 (the hand
// controller's sign), and from hanging it brings the scaled energy to within 0.1 of upright's
// before the cart leaves its track, from five random hanging starts.
TEST(Swingup, FixedWeightsOnTheEnergyCodePumpTheSwingToUprightsEnergy) {
  CartPoleTaskParams p = preset("cac-swingup-gated").task;
  RbfGrid& g = rbf_grid(p);
  g.energy = 7;
  CartPoleTask task(p, kDt);
  const int n = task.observation_dim();
  // A gentle pump: the push stays below full over the swing, so the cart wanders less than a
  // metre (a gain of 1 saturates and drives it off the track, as the hand controller would
  // without its centring term).
  constexpr double kGain = 0.5;
  std::vector<double> w(static_cast<std::size_t>(n), 0.0);
  const double spacing = (g.energy_hi - g.energy_lo) / (g.energy - 1);
  for (int k = 0; k < g.energy; ++k) {
    w[static_cast<std::size_t>(n - g.energy + k)] =
        kGain * (g.energy_lo + k * spacing) * g.theta_dot_max;
  }
  for (const std::uint64_t seed : {1, 2, 3, 4, 5}) {
    std::span<const double> obs = task.reset(seed);
    double best = -1.0;
    for (int step_no = 0; step_no < 2000 && best <= -0.1; ++step_no) {
      const double u =
          std::clamp(std::inner_product(w.begin(), w.end(), obs.begin(), 0.0), -1.0, 1.0);
      const StepResult r = step(task, u);
      ASSERT_FALSE(r.terminated) << "seed " << seed << ": left the track at step " << step_no;
      obs = r.observation;
      const sim::CartPoleState s = task.state();
      best = std::max(best, scaled_pole_energy(s.theta, s.theta_dot, p.physics.pole_half_length,
                                               p.physics.gravity));
    }
    EXPECT_GT(best, -0.1) << seed;
  }
}

// The critic-only value code of cac-boot-swingup-peak: its actor reads exactly the gated
// observation (the grid and the linear upright features), its critic the quadratic features too.
TEST(Swingup, ThePeakPresetsActorReadsTheGatedObservationAndItsCriticTheQuadraticOnes) {
  const TrainConfig peak = preset("cac-boot-swingup-peak");
  const TrainConfig gated = preset("cac-swingup-gated");
  ASSERT_TRUE(rbf_grid(peak.task).upright_quadratic);
  const CartPoleTask with(peak.task, kDt);
  const CartPoleTask without(gated.task, kDt);
  EXPECT_EQ(test::value_of(peak, "agent.actor_code.inputs"), without.observation_dim());
  EXPECT_EQ(with.observation_dim(), without.observation_dim() + kUprightQuadraticFeatures);
}

// cac-bounded-swingup-gated is exactly the setting issue 31's phase 5 screened and confirmed as
// --set pairs on cac-swingup-gated (docs/data/swing12/confirm-settings.txt): m 0.5 and B 8.
TEST(Swingup, TheBoundedPresetIsTheScreenedSetting) {
  TrainConfig screened = preset("cac-swingup-gated", "swingup");
  set_param(screened, "agent.signal_mix.baseline_weight", "0.5");
  set_param(screened, "agent.actor.weight_bound", "8");
  EXPECT_EQ(params_to_json(preset("cac-bounded-swingup-gated", "swingup")),
            params_to_json(screened));
  EXPECT_EQ(test::value_of(preset("cac-swingup-gated", "swingup"), "agent.actor.weight_bound"),
            0.0);
}

// cac-bounded-swingup-critic-grid is exactly the setting issue 31's phase 9 screened and
// confirmed as --set pairs on cac-swingup-gated (docs/data/swing14/confirm-settings.txt), and its
// actor reads the bounded preset's whole observation while the critic reads 625 more inputs.
TEST(Swingup, TheCriticGridPresetIsTheScreenedSetting) {
  TrainConfig screened = preset("cac-swingup-gated", "swingup");
  for (const auto& [key, value] : {std::pair{"agent.signal_mix.baseline_weight", "0.5"},
                                   {"agent.actor.weight_bound", "8"},
                                   {"task.rbf.upright_grid", "5"},
                                   {"task.rbf.upright_grid_cart", "true"},
                                   {"task.rbf.upright_grid_odd", "false"},
                                   {"agent.actor_code.kind", "prefix"},
                                   {"agent.actor_code.inputs", "760"}}) {
    set_param(screened, key, value);
  }
  const TrainConfig grid = preset("cac-bounded-swingup-critic-grid", "swingup");
  EXPECT_EQ(params_to_json(grid), params_to_json(screened));
  const CartPoleTask with(grid.task, kDt);
  const CartPoleTask without(preset("cac-bounded-swingup-gated", "swingup").task, kDt);
  EXPECT_EQ(test::value_of(grid, "agent.actor_code.inputs"), without.observation_dim());
  EXPECT_EQ(with.observation_dim(), without.observation_dim() + 625);
}

// The gated code can express the hand catch: with zero weights on the grid units and the catch
// gains, scaled to the features, on the four upright features, the actor's greedy action is
// tanh(g(theta) a_catch / a_max) in every state, and it catches the pole from tilted and moving
// starts and holds it for the whole 20 s episode: a successful episode.
TEST(Swingup, FixedWeightsOnTheGatedCodeCatchAndHold) {
  const TrainConfig cfg = preset("cac-swingup-gated");
  const RbfGrid& g = rbf_grid(cfg.task);
  CartPoleTask task(cfg.task, kDt);
  const int n = task.observation_dim();
  Rng rng(1);
  core::Actor actor(
      core::effective_actor_params(cfg.agent.algo.as<core::CacParams>().actor.actor, kDt), n, 1,
      rng);
  actor.set_exploration(false);
  core::RowMatrix w = core::RowMatrix::Zero(1, n);
  const int f = n - kUprightFeatures;  // the features' order: theta, theta_dot, x, x_dot
  w(0, f) = -kCatchGain[2] / swingup_accel() * g.upright_theta_scale;
  w(0, f + 1) = -kCatchGain[3] / swingup_accel() * g.upright_theta_dot_scale;
  w(0, f + 2) = -kCatchGain[0] / swingup_accel() * cfg.task.fail_x;
  w(0, f + 3) = -kCatchGain[1] / swingup_accel() * g.x_dot_max;
  actor.set_output_weights(w);
  const std::array<sim::CartPoleState, 4> starts{{{0.0, 0.0, 10 * kDeg, 0.0},
                                                  {0.0, 0.0, -10 * kDeg, 0.5},
                                                  {0.5, 0.3, 5 * kDeg, -0.5},
                                                  {-0.5, 0.0, 2 * kPi + 8 * kDeg, 0.0}}};
  for (const auto& start : starts) {
    std::span<const double> obs = task.reset_to(start);
    std::array<double, 1> a{};
    StepResult r;
    do {
      actor.act(obs, a);
      const auto s = task.state();
      ASSERT_NEAR(a[0],
                  std::tanh(upright_gate(s.theta, g.gate_power) * catch_accel(s) / swingup_accel()),
                  1e-12);
      r = task.step(a);
      obs = r.observation;
    } while (!r.terminated && !r.truncated);
    EXPECT_TRUE(r.success) << start.theta;
  }
}

// The old swing-up names are aliases of their learner on the task; the gated presets run on the
// swing-up only, with the upright features on.
TEST(Swingup, OldNamesAreTheirLearnerOnTheTaskAndGatedOnesRunThereOnly) {
  const PresetStore& store = PresetStore::shipped();
  for (const char* learner : {"cac", "cac-linear", "cac-nocritic", "pg"}) {
    const std::string alias = std::string(learner) + "-swingup";
    EXPECT_EQ(params_to_json(preset(alias)), params_to_json(preset(learner, "swingup"))) << alias;
    const LearnerRun gated = resolve_learner(store, alias + "-gated", std::nullopt, std::nullopt);
    EXPECT_EQ(gated.task, "swingup");
    EXPECT_TRUE(rbf_grid(gated.cfg.task).upright_linear) << alias;
    EXPECT_EQ(gated.cfg.task.observation.name(), "rbf");
    for (const char* key : {"agent.algo", "agent.critic.kind"}) {
      EXPECT_EQ(test::value_of(gated.cfg, key), test::value_of(preset(learner, "swingup"), key));
    }
    EXPECT_THROW(resolve_learner(store, alias + "-gated", "paper2014", std::nullopt), UsageError);
    gated.cfg.validate();
  }
}

}  // namespace
}  // namespace cac::tasks

// Tests of the RL-neuron actor: unbiased node-perturbation gradient, trace and update formulas,
// exploration switch, clipping, the weight bound, the failure step's scale, the step schedule,
// save/restore, validation.
#include "cac/core/actor.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cac/base/error.h"

namespace cac::core {
namespace {

// One tanh unit, one-step episodes, reward R(a, z) = -(a - t(z))^2 with a = phi(w.z) + sigma
// and a smooth target t(z) = 0.5 tanh(w*.z). Over a fixed set of inputs z_m,
//   J(w) = mean_m E_sigma R = mean_m [-(phi(w.z_m) - t_m)^2] - s^2,
//   dJ/dw = mean_m [-2 (phi(w.z_m) - t_m) phi'(w.z_m) z_m].
// The actor's update is eps * R * sigma * phi' * z, whose mean is eps s^2 dJ/dw (REINFORCE for a
// Gaussian unit). Its average over many samples must point along dJ/dw: cosine >= 0.95. The
// learning rate is tiny so the weights stay (to < 1e-2, against weights ~0.3) at the point
// where dJ/dw is evaluated.
TEST(Actor, MeanUpdateFollowsTheTrueGradientOfExpectedReward) {
  ActorParams p;
  p.noise_std = 0.1;
  p.learning_rate = 1e-6;
  p.bias_input = true;
  const int n = 3;
  Rng rng(21);
  Actor actor(p, n, 1, rng);
  RowMatrix w0(1, n + 1);
  w0 << 0.4, -0.3, 0.2, 0.1;
  actor.set_output_weights(w0);
  const Eigen::Vector4d w_star(-0.5, 0.8, 0.3, -0.2);
  const int m_inputs = 16;
  std::vector<Eigen::Vector4d> zs;
  for (int m = 0; m < m_inputs; ++m) {
    zs.emplace_back(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), p.bias_value);
  }
  auto target = [&](const Eigen::Vector4d& z) { return 0.5 * std::tanh(w_star.dot(z)); };
  Eigen::Vector4d grad = Eigen::Vector4d::Zero();
  for (const auto& z : zs) {
    const double a = w0.row(0).dot(z);
    grad += -2.0 * (std::tanh(a) - target(z)) * (1.0 - std::tanh(a) * std::tanh(a)) * z;
  }
  grad /= m_inputs;
  const int samples = 200000;
  for (int i = 0; i < samples; ++i) {
    const auto& z = zs[static_cast<std::size_t>(i % m_inputs)];
    double out = 0.0;
    actor.act(std::span<const double>(z.data(), n), std::span<double>(&out, 1));
    const double reward = -(out - target(z)) * (out - target(z));
    actor.learn(reward);
    actor.reset_traces();  // one-step episodes
  }
  const Eigen::Vector4d update = (actor.output_weights() - w0).row(0).transpose();
  const double cosine = update.dot(grad) / (update.norm() * grad.norm());
  EXPECT_GE(cosine, 0.95) << "update " << update.transpose() << " grad " << grad.transpose();
  // And the magnitude is eps * s^2 * samples * dJ/dw, within the Monte-Carlo error.
  const double expected_norm = p.learning_rate * p.noise_std * p.noise_std * samples * grad.norm();
  EXPECT_NEAR(update.norm() / expected_norm, 1.0, 0.1);
  EXPECT_LT((actor.output_weights() - w0).norm(), 1e-2);
}

// Hidden units estimate their own gradient from their own noise. With small noise the
// expected reward is, to O(s^2), the reward of the noise-free network, whose gradient with
// respect to the hidden weights we get by central differences. Cosine >= 0.95 again.
TEST(Actor, HiddenUnitsFollowTheGradientWithTheirOwnNoise) {
  ActorParams p;
  p.hidden_units = 2;
  p.noise_std = 0.05;
  p.learning_rate = 1e-6;
  p.bias_input = true;
  p.init_weight_range = 0.8;
  Rng rng(5);
  Actor actor(p, 2, 1, rng);
  const RowMatrix wh0 = actor.hidden_weights();
  const RowMatrix wo0 = actor.output_weights();
  const std::vector<Eigen::Vector2d> xs = {{0.5, -0.3}, {-0.7, 0.2}, {0.1, 0.9}, {-0.4, -0.8}};
  const std::vector<double> targets = {0.3, -0.2, 0.1, 0.4};
  auto reward_free = [&](const RowMatrix& wh, int m) {  // noise-free network's reward
    const Eigen::Vector3d zh(xs[m][0], xs[m][1], p.bias_value);
    Eigen::Vector3d zo;
    zo << std::tanh(wh.row(0).dot(zh)), std::tanh(wh.row(1).dot(zh)), p.bias_value;
    const double y = std::tanh(wo0.row(0).dot(zo));
    return -(y - targets[m]) * (y - targets[m]);
  };
  Eigen::VectorXd grad(6);
  for (int i = 0; i < 6; ++i) {
    RowMatrix plus = wh0, minus = wh0;
    const double h = 1e-6;
    plus(i / 3, i % 3) += h;
    minus(i / 3, i % 3) -= h;
    double g = 0.0;
    for (int m = 0; m < 4; ++m) g += (reward_free(plus, m) - reward_free(minus, m)) / (2 * h);
    grad[i] = g / 4;
  }
  for (int i = 0; i < 400000; ++i) {
    const int m = i % 4;
    double out = 0.0;
    actor.act(std::span<const double>(xs[m].data(), 2), std::span<double>(&out, 1));
    actor.learn(-(out - targets[m]) * (out - targets[m]));
    actor.reset_traces();
  }
  const RowMatrix d = actor.hidden_weights() - wh0;
  const Eigen::VectorXd update = Eigen::Map<const Eigen::VectorXd>(d.data(), 6);
  const double cosine = update.dot(grad) / (update.norm() * grad.norm());
  EXPECT_GE(cosine, 0.95) << "update " << update.transpose() << " grad " << grad.transpose();
}

// Eq. 8 and the update rule, checked one step at a time against the formula.
TEST(Actor, TraceAndUpdateFollowTheFormulas) {
  ActorParams p;
  p.trace_decay = 0.9;
  p.learning_rate = 0.5;
  p.noise_std = 0.2;
  p.init_weight_range = 0.5;
  p.bias_input = true;
  Rng rng(3);
  Actor actor(p, 2, 1, rng);
  RowMatrix e_prev = RowMatrix::Zero(1, 3);
  for (int t = 0; t < 5; ++t) {
    const double x[2] = {0.3 * t, -0.2};
    const RowMatrix w = actor.output_weights();
    double out = 0.0;
    actor.act(x, std::span<double>(&out, 1));
    const Eigen::Vector3d z(x[0], x[1], 1.0);
    const double a = w.row(0).dot(z);
    const double sigma = actor.last_output_noise()[0];
    EXPECT_DOUBLE_EQ(out, std::clamp(std::tanh(a) + sigma, -1.0, 1.0));
    const RowMatrix e_expected =
        0.9 * e_prev + sigma * (1 - std::tanh(a) * std::tanh(a)) * z.transpose();
    EXPECT_LE((actor.output_trace() - e_expected).norm(), 1e-15);
    e_prev = actor.output_trace();
    actor.learn(0.7);
    EXPECT_LE((actor.output_weights() - (w + 0.5 * 0.7 * e_prev)).norm(), 1e-15);
  }
}

// AR(1) noise (noise_correlation rho): stationary std s and lag-1 correlation rho, restarted
// by reset_traces(); the trace takes the innovation's score nu/(1-rho^2) (g(t) - rho g(t-1)),
// nu = sigma(t) - rho sigma(t-1), which is the exact score of the Gaussian AR(1) likelihood.
TEST(Actor, CorrelatedNoiseIsAr1AndTheTraceIsItsScore) {
  constexpr double kRho = 0.9, kStd = 0.2, kDecay = 0.8;
  ActorParams p;
  p.noise_correlation = kRho;
  p.noise_std = kStd;
  p.trace_decay = kDecay;
  p.init_weight_range = 0.5;
  Rng rng(5);
  Actor actor(p, 2, 1, rng);
  const RowMatrix w = actor.output_weights();
  const int n = 200000;
  double s1 = 0, s2 = 0, s11 = 0, prev = 0, e_err = 0;
  RowMatrix e = RowMatrix::Zero(1, 2), g_prev = e;
  for (int t = 0; t < n; ++t) {
    const double x[2] = {std::sin(0.01 * t), std::cos(0.013 * t)};
    double out = 0.0;
    actor.act(x, std::span<double>(&out, 1));
    const Eigen::Vector2d z(x[0], x[1]);
    const double d = 1 - std::pow(std::tanh(w.row(0).dot(z)), 2);
    const double sigma = actor.last_output_noise()[0];
    const RowMatrix g = d * z.transpose();
    if (t == 0) {
      e = sigma * g;
    } else {
      const double nu = sigma - kRho * prev;
      e = kDecay * e + nu / (1 - kRho * kRho) * (g - kRho * g_prev);
      s11 += sigma * prev;
    }
    e_err = std::max(e_err, (actor.output_trace() - e).norm());
    g_prev = g;
    s1 += sigma;
    s2 += sigma * sigma;
    prev = sigma;
  }
  EXPECT_LE(e_err, 1e-9);
  // Effective sample size of an AR(1) series: n (1-rho)/(1+rho) ~ n/19; se of the std about
  // s/sqrt(2 n/19) = 0.0021 and of the lag-1 correlation about 0.003: tolerances are ~4.5 se.
  const double mean = s1 / n, var = s2 / n - mean * mean;
  EXPECT_NEAR(std::sqrt(var), kStd, 0.01);
  EXPECT_NEAR(s11 / (n - 1) / var, kRho, 0.015);
  actor.reset_traces();  // a new episode: a fresh stationary draw, the white-noise trace
  double out = 0.0;
  const double x[2] = {0.5, 0.5};
  actor.act(x, std::span<double>(&out, 1));
  const double d = 1 - std::pow(std::tanh(w.row(0).dot(Eigen::Vector2d(0.5, 0.5))), 2);
  EXPECT_NEAR(actor.output_trace()(0, 0), actor.last_output_noise()[0] * d * 0.5, 1e-15);
}

// White noise (rho = 0) is the paper's rule bit for bit: no AR(1) state in the save format.
TEST(Actor, WhiteNoiseSavesNoAr1State) {
  ActorParams p;
  Rng rng(3);
  const Actor a(p, 2, 1, rng);
  EXPECT_FALSE(a.to_json().contains("ar1_noise"));
  p.noise_correlation = 0.5;
  Rng rng2(3);
  const Actor b(p, 2, 1, rng2);
  EXPECT_TRUE(b.to_json().contains("ar1_noise"));
}

TEST(Actor, ZeroInitWithoutBiasAndClippedActions) {
  ActorParams p;  // cart-pole defaults: no bias, w0 = 0
  Rng rng(1);
  Actor actor(p, 2, 1, rng);
  EXPECT_EQ(actor.output_weights().cols(), 2);
  EXPECT_EQ(actor.output_weights().norm(), 0.0);
  RowMatrix big(1, 2);
  big << 50.0, 0.0;
  actor.set_output_weights(big);
  p.noise_std = 1.0;
  Actor noisy(p, 2, 1, rng);
  noisy.set_output_weights(big);
  for (int i = 0; i < 100; ++i) {
    const double x[2] = {1.0, 0.0};
    double out = 0.0;
    noisy.act(x, std::span<double>(&out, 1));
    EXPECT_LE(std::abs(out), 1.0);
  }
}

TEST(Actor, ExplorationOffIsDeterministicAndLeavesTracesAlone) {
  ActorParams p;
  p.init_weight_range = 0.5;
  Rng rng(2);
  Actor actor(p, 2, 2, rng);
  actor.set_exploration(false);
  const double x[2] = {0.4, -0.6};
  double out[2];
  actor.act(x, out);
  for (int j = 0; j < 2; ++j)
    EXPECT_DOUBLE_EQ(out[j],
                     std::tanh(actor.output_weights().row(j).dot(Eigen::Vector2d(0.4, -0.6))));
  EXPECT_EQ(actor.output_trace().norm(), 0.0);
  const RowMatrix w = actor.output_weights();
  actor.learn(10.0);
  EXPECT_EQ((actor.output_weights() - w).norm(), 0.0);
}

// A restored actor continues with the same noise and weights; with AR(1) noise its noise
// state and last scores travel with the save too.
void expect_round_trip_continues(double noise_correlation) {
  ActorParams p;
  p.noise_correlation = noise_correlation;
  p.hidden_units = 3;
  p.init_weight_range = 0.3;
  p.bias_input = true;
  Rng rng(8);
  Actor a(p, 2, 1, rng);
  const double x[2] = {0.1, 0.2};
  double out = 0;
  for (int t = 0; t < 3; ++t) {
    a.act(x, std::span<double>(&out, 1));
    a.learn(0.1);
  }
  Rng other(77);
  Actor b(p, 2, 1, other);
  b.from_json(nlohmann::json::parse(a.to_json().dump()));
  for (int t = 0; t < 5; ++t) {
    double oa = 0, ob = 0;
    a.act(x, std::span<double>(&oa, 1));
    b.act(x, std::span<double>(&ob, 1));
    EXPECT_EQ(oa, ob);
    a.learn(0.3);
    b.learn(0.3);
  }
  ActorParams q = p;
  q.hidden_units = 2;
  Actor c(q, 2, 1, other);
  EXPECT_THROW(c.from_json(a.to_json()), UsageError);
}

// The weight bound B (weight_bound): after every update each weight is the unbounded step
// clipped to [-B, B], w <- clamp(w + eps r e, -B, B), so the bound holds after any sequence of
// updates, on both layers and the bias weights, and is reached (the rewards are large).
TEST(Actor, WeightBoundHoldsAfterAnyUpdateSequence) {
  ActorParams p;
  p.hidden_units = 3;
  p.bias_input = true;
  p.init_weight_range = 0.5;
  p.noise_std = 0.3;
  p.learning_rate = 5.0;
  p.weight_bound = 1.5;
  Rng rng(17);
  Actor actor(p, 4, 2, rng);
  Rng draws(18);
  bool reached = false;
  for (int t = 0; t < 3000; ++t) {
    const double x[4] = {draws.uniform(-3, 3), draws.uniform(-3, 3), draws.uniform(-3, 3),
                         draws.uniform(-3, 3)};
    double out[2];
    actor.act(x, out);
    const RowMatrix wo = actor.output_weights();
    const RowMatrix eo = actor.output_trace();
    const double r = draws.uniform(-10, 10);
    actor.learn(r);
    const RowMatrix expected = (wo + p.learning_rate * r * eo).cwiseMax(-1.5).cwiseMin(1.5);
    ASSERT_EQ(actor.output_weights(), expected) << "step " << t;
    ASSERT_LE(actor.output_weights().cwiseAbs().maxCoeff(), 1.5);
    ASSERT_LE(actor.hidden_weights().cwiseAbs().maxCoeff(), 1.5);
    reached = reached || actor.output_weights().cwiseAbs().maxCoeff() == 1.5;
    if (t % 50 == 49) actor.reset_traces();
  }
  EXPECT_TRUE(reached);
  EXPECT_TRUE(actor.finite());
}

// Two actors' actions on the same input, drawn uniformly in [-2, 2]^dim (dim <= 3), and the
// reward drawn after it, uniformly in [-3, 3]: the step of the lockstep tests below.
struct Lockstep {
  double ya = 0.0, yb = 0.0, r = 0.0;
};
Lockstep act_both(Actor& a, Actor& b, std::size_t dim, Rng& draws) {
  double x[3] = {0.0, 0.0, 0.0};
  for (std::size_t k = 0; k < dim; ++k) x[k] = draws.uniform(-2, 2);
  Lockstep s;
  a.act(std::span<const double>(x, dim), std::span<double>(&s.ya, 1));
  b.act(std::span<const double>(x, dim), std::span<double>(&s.yb, 1));
  s.r = draws.uniform(-3, 3);
  return s;
}

// Off (0) is the unbounded rule, and a bound no weight reaches changes nothing: with B = 1e300
// the weights, traces and actions are bit for bit those of the unbounded actor.
TEST(Actor, AnUnreachedWeightBoundIsBitIdenticalToNone) {
  ActorParams p;
  p.hidden_units = 2;
  p.bias_input = true;
  p.init_weight_range = 0.5;
  p.learning_rate = 2.0;
  ActorParams q = p;
  q.weight_bound = 1e300;
  Rng ra(9), rb(9), draws(10);
  Actor a(p, 3, 1, ra);
  Actor b(q, 3, 1, rb);
  for (int t = 0; t < 2000; ++t) {
    const Lockstep s = act_both(a, b, 3, draws);
    ASSERT_EQ(s.ya, s.yb) << "step " << t;
    a.learn(s.r);
    b.learn(s.r);
  }
  EXPECT_EQ(a.output_weights(), b.output_weights());
  EXPECT_EQ(a.hidden_weights(), b.hidden_weights());
  EXPECT_EQ(a.output_trace(), b.output_trace());
  EXPECT_GT(a.output_weights().cwiseAbs().maxCoeff(), 1.0);  // the weights did move
}

// A weight at +B: an update that pushes it outward leaves it at B; one of the opposite sign moves
// it inward by exactly the unbounded step (the bound keeps no memory of the excess), so a wrong
// sign at the bound can be undone by one update of the size that set it.
TEST(Actor, AWeightAtTheBoundMovesInwardUnderAnOppositeUpdate) {
  ActorParams p;
  p.noise_std = 0.5;
  p.learning_rate = 1.0;
  p.weight_bound = 2.0;
  Rng rng(4);
  Actor actor(p, 1, 1, rng);
  RowMatrix w(1, 1);
  w << 2.0;
  const double x[1] = {0.1};
  double out = 0.0;
  actor.set_output_weights(w);
  actor.act(x, std::span<double>(&out, 1));
  const double e = actor.output_trace()(0, 0);
  ASSERT_NE(e, 0.0);
  const double outward = (e > 0 ? 1.0 : -1.0) * 0.5 / std::abs(e);  // eps r e = +0.5
  actor.learn(outward);
  EXPECT_EQ(actor.output_weights()(0, 0), 2.0);
  actor.learn(-outward);  // eps r e = -0.5, the same trace
  EXPECT_EQ(actor.output_weights()(0, 0), 2.0 + 1.0 * -outward * e);
  EXPECT_NEAR(actor.output_weights()(0, 0), 1.5, 1e-15);
  w << -2.0;  // and symmetrically at -B
  actor.set_output_weights(w);
  actor.learn(-outward);
  EXPECT_EQ(actor.output_weights()(0, 0), -2.0);
  actor.learn(outward);
  EXPECT_NEAR(actor.output_weights()(0, 0), -1.5, 1e-15);
}

// The failure step's scale f (failure_step_scale): learn_at_failure is the update with the step
// (epsilon_a f) r_int, so it is bit for bit learn() of an actor whose learning rate is
// epsilon_a f (the same products in the same order), on both layers and through the bound;
// f = 1 is learn() itself and f = 0 leaves every weight where it was.
TEST(Actor, TheFailureStepIsTheStepOfTheScaledLearningRate) {
  ActorParams p;
  p.hidden_units = 2;
  p.bias_input = true;
  p.init_weight_range = 0.5;
  p.noise_std = 0.3;
  p.learning_rate = 3.0;
  p.weight_bound = 2.0;
  for (const double f : {1.0, 0.5, 0.25, 0.3, 0.0}) {
    ActorParams scaled = p;
    scaled.failure_step_scale = f;
    ActorParams reference = p;
    reference.learning_rate = p.learning_rate * f;
    Rng ra(5), rb(5), draws(6);
    Actor a(scaled, 3, 1, ra);
    Actor b(reference, 3, 1, rb);
    for (int t = 0; t < 400; ++t) {
      const double r = act_both(a, b, 3, draws).r;
      const RowMatrix wo = a.output_weights(), wh = a.hidden_weights();
      a.learn_at_failure(r);
      b.learn(r);
      ASSERT_EQ(a.output_weights(), b.output_weights()) << "f " << f << " step " << t;
      ASSERT_EQ(a.hidden_weights(), b.hidden_weights()) << "f " << f << " step " << t;
      if (f == 0.0) {
        ASSERT_EQ(a.output_weights(), wo) << "step " << t;
        ASSERT_EQ(a.hidden_weights(), wh) << "step " << t;
      }
      if (t % 40 == 39) {
        a.reset_traces();
        b.reset_traces();
      }
    }
  }
}

// f = 1 (the default, every preset): learn_at_failure is learn() bit for bit, the same weights
// and actions over a long sequence of updates.
TEST(Actor, AFailureStepScaleOfOneIsTheOrdinaryStep) {
  ActorParams p;
  p.hidden_units = 2;
  p.init_weight_range = 0.5;
  p.learning_rate = 2.0;
  ASSERT_EQ(p.failure_step_scale, 1.0);
  Rng ra(11), rb(11), draws(12);
  Actor a(p, 2, 1, ra);
  Actor b(p, 2, 1, rb);
  for (int t = 0; t < 1000; ++t) {
    const Lockstep s = act_both(a, b, 2, draws);
    ASSERT_EQ(s.ya, s.yb) << "step " << t;
    a.learn(s.r);
    b.learn_at_failure(s.r);
  }
  EXPECT_EQ(a.output_weights(), b.output_weights());
  EXPECT_EQ(a.hidden_weights(), b.hidden_weights());
  EXPECT_GT(a.output_weights().cwiseAbs().maxCoeff(), 1.0);  // the weights did move
}

// The step schedule "caught" (actor.step_schedule): until an exploring episode's return
// reaches catch_return the actor is bit for bit the constant-schedule actor of learning_rate;
// from the latch on, every update (learn and learn_at_failure) is bit for bit that of an actor
// whose learning rate is caught_learning_rate. A return below the threshold, or an episode with
// exploration off, does not latch; the latch never comes undone.
TEST(Actor, TheCaughtScheduleSwitchesTheStepAtTheFirstCatchForGood) {
  ActorParams p;
  p.hidden_units = 2;
  p.bias_input = true;
  p.init_weight_range = 0.5;
  p.noise_std = 0.3;
  p.learning_rate = 3.0;
  p.weight_bound = 4.0;
  p.failure_step_scale = 0.5;
  ActorParams q = p;
  q.step_schedule = ActorStepSchedule::Caught;
  q.catch_return = 15.0;
  q.caught_learning_rate = 1.0;
  ActorParams slow = p;
  slow.learning_rate = q.caught_learning_rate;
  Rng ra(5), rb(5), rc(5), draws(6);
  Actor a(q, 3, 1, ra);    // the schedule
  Actor old(p, 3, 1, rb);  // learning_rate throughout
  // caught_learning_rate throughout, from a's whole state (weights, noise) at the catch
  Actor after(slow, 3, 1, rc);
  // Episode returns: below, at exploration off, just below, at the threshold, below again.
  const double returns[] = {3.0, 20.0, 14.999999, 15.0, -5.0, 2.0};
  bool latched = false;
  for (int episode = 0; episode < 6; ++episode) {
    for (int t = 0; t < 40; ++t) {
      Actor& twin = latched ? after : old;
      const double r = act_both(a, twin, 3, draws).r;
      if (t == 39) {
        a.learn_at_failure(r);
        twin.learn_at_failure(r);
      } else {
        a.learn(r);
        twin.learn(r);
      }
      ASSERT_EQ(a.output_weights(), twin.output_weights()) << episode << " " << t;
      ASSERT_EQ(a.hidden_weights(), twin.hidden_weights()) << episode << " " << t;
    }
    if (episode == 1) a.set_exploration(false);  // a greedy episode's return does not count
    a.end_of_episode(returns[episode]);
    old.end_of_episode(returns[episode]);  // the constant schedule ignores every return
    if (episode == 1) a.set_exploration(true);
    EXPECT_FALSE(old.caught());
    EXPECT_EQ(old.step(), p.learning_rate);
    EXPECT_EQ(a.caught(), episode >= 3) << episode;
    EXPECT_EQ(a.step(), episode >= 3 ? 1.0 : 3.0) << episode;
    if (a.caught() && !latched) {
      latched = true;
      nlohmann::json state = a.to_json();
      state.erase("caught");  // `after` has the constant schedule
      after.from_json(state);
    }
    a.reset_traces();
    old.reset_traces();
    after.reset_traces();
  }
  EXPECT_TRUE(latched);
}

// The latch is state: saved under "caught" (only by a caught-schedule actor, so the constant
// schedule's saved state is what it was) and restored, and a malformed or impossible value is
// refused naming the field.
TEST(Actor, TheCatchLatchIsSavedAndRestored) {
  ActorParams p;
  p.step_schedule = ActorStepSchedule::Caught;
  p.catch_return = 1.0;
  Rng r1(3), r2(3);
  Actor a(p, 2, 1, r1);
  EXPECT_FALSE(a.to_json().at("caught").get<bool>());
  a.end_of_episode(1.0);
  ASSERT_TRUE(a.caught());
  Actor b(p, 2, 1, r2);
  b.from_json(a.to_json());
  EXPECT_TRUE(b.caught());
  EXPECT_EQ(b.to_json().dump(), a.to_json().dump());
  nlohmann::json bad = a.to_json();
  bad["caught"] = 1;
  EXPECT_THROW(b.from_json(bad), UsageError);
  ActorParams c;
  Rng r3(3);
  Actor constant(c, 2, 1, r3);
  EXPECT_FALSE(constant.to_json().contains("caught"));
  EXPECT_THROW(constant.from_json(a.to_json()), UsageError);  // caught: true, schedule constant
  nlohmann::json off = a.to_json();
  off["caught"] = false;
  constant.from_json(off);
  EXPECT_FALSE(constant.caught());
}

TEST(Actor, JsonRoundTripContinuesTheSameNoise) {
  expect_round_trip_continues(0.0);
  expect_round_trip_continues(0.8);
}

TEST(Actor, ValidationNamesTheField) {
  auto message = [](const ActorParams& p) {
    try {
      p.validate("actor.");
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  ActorParams p;
  EXPECT_EQ(message(p), "");
  p.trace_decay = 1.0;
  EXPECT_NE(message(p).find("actor.trace_decay"), std::string::npos);
  p = {};
  p.noise_std = -0.1;
  EXPECT_NE(message(p).find("actor.noise_std"), std::string::npos);
  p = {};
  p.hidden_units = -1;
  EXPECT_NE(message(p).find("actor.hidden_units"), std::string::npos);
  p = {};
  p.noise_correlation = 1.0;
  EXPECT_NE(message(p).find("actor.noise_correlation"), std::string::npos);
  p.noise_correlation = -0.1;
  EXPECT_NE(message(p).find("actor.noise_correlation"), std::string::npos);
  for (const double b : {-1.0, std::nan(""), HUGE_VAL}) {
    p = {};
    p.weight_bound = b;
    EXPECT_NE(message(p).find("actor.weight_bound"), std::string::npos) << b;
  }
  p = {};
  p.init_weight_range = 0.5;
  p.weight_bound = 0.4;  // the initial weights would break it
  EXPECT_NE(message(p).find("actor.weight_bound"), std::string::npos);
  p.weight_bound = 0.5;
  EXPECT_EQ(message(p), "");
  for (const double f : {-0.1, 1.5, std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    p = {};
    p.failure_step_scale = f;
    EXPECT_NE(message(p).find("actor.failure_step_scale"), std::string::npos) << f;
  }
  for (const double f : {0.0, 0.5, 1.0}) {
    p = {};
    p.failure_step_scale = f;
    EXPECT_EQ(message(p), "") << f;
  }
  for (const double g : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    p = {};
    p.step_schedule = ActorStepSchedule::Caught;
    p.catch_return = g;
    EXPECT_NE(message(p).find("actor.catch_return"), std::string::npos) << g;
    p.step_schedule = ActorStepSchedule::Constant;  // the constant schedule has no such key
    EXPECT_EQ(message(p), "") << g;
  }
  for (const double e : {-1.0, std::nan(""), HUGE_VAL}) {
    p = {};
    p.step_schedule = ActorStepSchedule::Caught;
    p.caught_learning_rate = e;
    EXPECT_NE(message(p).find("actor.caught_learning_rate"), std::string::npos) << e;
  }
  p = {};
  p.step_schedule = ActorStepSchedule::Caught;
  p.catch_return = -3.0;  // a return may be negative (a task of costs)
  p.caught_learning_rate = 0.0;
  EXPECT_EQ(message(p), "");
}

}  // namespace
}  // namespace cac::core

// Tests of the CAC agent: the Kimura-Kobayashi identity (actor-critic update == REINFORCE with
// baseline V), the coupling signal at every step, terminal vs truncated episode ends.
#include "core/cac_agent.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "toy_task.h"

namespace cac::core {
namespace {

struct StepRecord {
  Eigen::VectorXd g;  // sigma(k) * phi'(w(k).z(k)) * z(k): the actor's eligibility increment
  double v;           // V(k)
  double reward;      // r(k) (r(0) = 0)
};

// Kimura-Kobayashi identity. With actor trace e(t) = sum_{k<=t} gamma^(t-k) g(k) and equal
// decays gamma_c = gamma_a = gamma, the accumulated actor update over an episode ending at T is
//   sum_{t=1..T} r_int(t) e(t-1) = sum_{k=0..T-1} g(k) sum_{t=k+1..T} gamma^(t-1-k) r_int(t).
// With r_int(t) = r(t) + gamma V(t) - V(t-1) the V terms telescope:
//   sum_{t=k+1..T} gamma^(t-1-k) [gamma V(t) - V(t-1)] = gamma^(T-k) V(T) - V(k),
// so  Delta w / eps_a = sum_k g(k) [G(k) - V(k) + gamma^(T-k) V(T)],
//   G(k) = sum_{t=k+1..T} gamma^(t-1-k) r(t)   (the discounted return after step k),
// i.e. REINFORCE with baseline V, exactly; V(T) = 0 at a terminal, and a time-out adds the
// bootstrap term gamma^(T-k) V(T). In normalized units G(k) is replaced by (1-gamma) G(k).
// The telescoping needs only that V(t-1) in r_int(t) is the value emitted at t-1, so it holds
// for any critic; the critic is frozen here (steps 0) as in the paper's argument. The actor
// keeps learning during the episode: g(k) is computed from the weights used at step k.
// Tolerance 1e-10 relative: the two sides differ only by the order of ~100 additions.
void check_identity(bool reward_units, int max_steps, bool expect_terminal) {
  AgentConfig cfg;
  cfg.tau_c = -test::ToyTask::kDt / std::log(0.95);
  cfg.actor.trace_decay = std::exp(-test::ToyTask::kDt / cfg.tau_c);  // == gamma_c bit for bit
  cfg.actor.init_weight_range = 0.5;
  cfg.actor.noise_std = 0.2;
  cfg.actor.learning_rate = 0.3;
  cfg.critic_step_rule = "fixed";
  cfg.critic.hidden_step = 0.0;
  cfg.critic.output_step = 0.0;
  cfg.critic.reward_units = reward_units;
  cfg.critic.readout_init_first = 0.7;
  CacAgent agent(cfg, test::ToyTask::kDt, 2, 1, 1234);
  ASSERT_EQ(agent.gamma_c(), cfg.actor.trace_decay);
  const double gamma = agent.gamma_c();
  test::ToyTask task;
  task.max_steps = max_steps;
  Rng rng(3);
  // Warm up so the actor weights are not special.
  for (int e = 0; e < 3; ++e) task.run_episode(agent, rng);
  const RowMatrix w0 = agent.actor().output_weights();
  std::vector<StepRecord> rec;
  const int steps = task.run_episode(agent, rng, [&](int, const std::array<double, 2>&, double r) {
    const Actor& a = agent.actor();
    const double z = a.output_weights().row(0).dot(a.last_output_input());
    StepRecord s;
    s.g = a.last_output_noise()[0] * (1.0 - std::tanh(z) * std::tanh(z)) * a.last_output_input();
    s.v = agent.value();
    s.reward = r;
    rec.push_back(s);
  });
  const bool terminal = steps < max_steps;
  ASSERT_EQ(terminal, expect_terminal);
  const int T = steps;
  const double final_reward = terminal ? -1.0 : 0.0;
  const double v_final = agent.value();  // 0 at a terminal, V(T) from x(T) at a time-out
  if (terminal) {
    EXPECT_EQ(v_final, 0.0);
  }
  // r(t) for t = 1..T.
  std::vector<double> r(static_cast<std::size_t>(T) + 1, 0.0);
  for (int t = 1; t < T; ++t)
    r[static_cast<std::size_t>(t)] = rec[static_cast<std::size_t>(t)].reward;
  r[static_cast<std::size_t>(T)] = final_reward;
  Eigen::VectorXd reinforce = Eigen::VectorXd::Zero(w0.cols());
  for (int k = 0; k < T; ++k) {
    double ret = 0.0;
    for (int t = T; t >= k + 1; --t) ret = r[static_cast<std::size_t>(t)] + gamma * ret;
    if (!reward_units) ret *= 1.0 - gamma;
    const auto& s = rec[static_cast<std::size_t>(k)];
    reinforce += s.g * (ret - s.v + std::pow(gamma, T - k) * v_final);
  }
  reinforce *= cfg.actor.learning_rate;
  const Eigen::VectorXd update = (agent.actor().output_weights() - w0).row(0).transpose();
  EXPECT_LE((update - reinforce).norm(), 1e-10 * reinforce.norm())
      << "update " << update.transpose() << " reinforce " << reinforce.transpose();
}

TEST(CacAgent, KimuraKobayashiIdentityTerminatedEpisode) { check_identity(true, 100000, true); }
TEST(CacAgent, KimuraKobayashiIdentityTruncatedEpisode) { check_identity(true, 20, false); }
TEST(CacAgent, KimuraKobayashiIdentityNormalizedUnits) { check_identity(false, 100000, true); }

// r_int(t) = r(t) + gamma_c V(t) - V(t-1) at every step, 0 at t = 0, and V(T) = 0 at a
// terminal.
TEST(CacAgent, IntrinsicRewardAtEveryStep) {
  AgentConfig cfg;
  cfg.actor.init_weight_range = 0.1;
  CacAgent agent(cfg, test::ToyTask::kDt, 2, 1, 5);
  EXPECT_DOUBLE_EQ(agent.gamma_c(), std::exp(-0.01 / 0.5));
  double v_prev = 0.0;
  double action = 0.0;
  agent.begin_episode();
  for (int t = 0; t < 20; ++t) {
    const double x[2] = {0.1 * t, -0.05 * t};
    const double r = t == 7 ? 0.5 : 0.0;
    agent.act(x, r, std::span<double>(&action, 1));
    const double expected = t == 0 ? 0.0 : r + agent.gamma_c() * agent.value() - v_prev;
    EXPECT_DOUBLE_EQ(agent.intrinsic_reward(), expected) << "t = " << t;
    v_prev = agent.value();
  }
  const double x[2] = {1.0, 1.0};
  agent.end_episode(x, -1.0, EpisodeEnd::Terminated);
  EXPECT_EQ(agent.value(), 0.0);
  EXPECT_DOUBLE_EQ(agent.intrinsic_reward(), -1.0 - v_prev);
  EXPECT_EQ(agent.actor().output_trace().norm(), 0.0);
}

TEST(CacAgent, TruncationBootstrapsOnTheLastObservation) {
  AgentConfig cfg;
  cfg.critic_step_rule = "fixed";  // frozen critic: V(T) is exactly predict(x(T))
  cfg.critic.hidden_step = 0.0;
  cfg.critic.output_step = 0.0;
  CacAgent agent(cfg, test::ToyTask::kDt, 2, 1, 6);
  agent.begin_episode();
  double action = 0.0;
  const double x[2] = {0.2, 0.1};
  agent.act(x, 0.0, std::span<double>(&action, 1));
  const double v_prev = agent.value();
  const double xt[2] = {0.4, -0.3};
  const double v_expected = agent.critic().predict(xt);
  agent.end_episode(xt, 0.0, EpisodeEnd::Truncated);
  EXPECT_EQ(agent.value(), v_expected);
  EXPECT_NE(agent.value(), 0.0);
  EXPECT_DOUBLE_EQ(agent.intrinsic_reward(), agent.gamma_c() * agent.value() - v_prev);
}

TEST(CacAgent, WithoutCriticTheActorGetsTheReward) {
  AgentConfig cfg;
  cfg.critic_kind = "none";
  CacAgent agent(cfg, test::ToyTask::kDt, 2, 1, 7);
  agent.begin_episode();
  double action = 0.0;
  const double x[2] = {0.2, 0.1};
  agent.act(x, 0.0, std::span<double>(&action, 1));
  agent.act(x, 0.25, std::span<double>(&action, 1));
  EXPECT_EQ(agent.intrinsic_reward(), 0.25);
  EXPECT_EQ(agent.value(), 0.0);
}

TEST(CacAgent, DtScaledCriticSteps) {
  AgentConfig cfg;
  for (double dt : {0.0025, 0.01, 0.02}) {
    CacAgent agent(cfg, dt, 2, 1, 1);
    const double gamma = std::exp(-dt / 0.5);
    EXPECT_DOUBLE_EQ(agent.critic_params().gamma, gamma);
    EXPECT_DOUBLE_EQ(agent.critic_params().hidden_step, 1e-2 * (1 - gamma) * dt / 0.01);
    EXPECT_DOUBLE_EQ(agent.critic_params().output_step, 1e-2 * (1 - gamma) * dt / 0.01);
  }
}

}  // namespace
}  // namespace cac::core

namespace cac::core {
namespace {

// Smoke test of the whole loop with the cart-pole defaults on the toy unstable task (not a
// result): success = 3 consecutive 10 s episodes, within 2000 episodes. Measured: 10/10 seeds
// (median ~8 episodes); asserting >= 8/10 leaves room for the heavy tail of spec §5.
TEST(CacAgent, LearnsTheToyBalancingTask) {
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const AgentConfig cfg;
    CacAgent agent(cfg, test::ToyTask::kDt, 2, 1, seed);
    test::ToyTask task;
    task.max_steps = 1000;
    Rng rng(seed + 100);
    int consecutive = 0;
    for (int ep = 0; ep < 2000 && consecutive < 3; ++ep) {
      consecutive = task.run_episode(agent, rng) >= task.max_steps ? consecutive + 1 : 0;
    }
    solved += consecutive >= 3 ? 1 : 0;
    EXPECT_TRUE(agent.finite());
  }
  EXPECT_GE(solved, 8);
}

}  // namespace
}  // namespace cac::core

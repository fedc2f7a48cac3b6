// Tests of the actor-critic agent: the Kimura-Kobayashi identity (actor-critic update ==
// REINFORCE with baseline V), the coupling signal at every step of the protocol, the same
// actor whatever drives it, the failure step's scale, the actor's step schedule, and a smoke test
// on the toy balancing task.
#include "cac/core/actor_critic_agent.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cac/base/params.h"
#include "cac/core/algos/cac.h"
#include "cac/core/algos/pg.h"
#include "cac/core/codes/registry.h"
#include "toy_task.h"

namespace cac::core {
namespace {

const CriticSignal& critic_signal(const ActorCriticAgent& a) {
  return dynamic_cast<const CriticSignal&>(a.signal());
}

// The actor-critic agent that make_agent builds for cac and pg.
std::unique_ptr<ActorCriticAgent> make_ac(const AgentConfig& cfg, double dt, int obs_dim,
                                          int action_dim, std::uint64_t seed) {
  std::unique_ptr<Agent> a = make_agent(cfg, dt, obs_dim, action_dim, seed);
  auto* ac = dynamic_cast<ActorCriticAgent*>(a.get());
  EXPECT_NE(ac, nullptr);
  (void)a.release();
  return std::unique_ptr<ActorCriticAgent>(ac);
}

CacParams& cac_of(AgentConfig& cfg) { return cfg.algo.as<CacParams>(); }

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
//
// With unequal decays (the actor's trace time constant `actor_tau_ratio` times the critic's,
// gamma_a != gamma_c) the V terms no longer telescope away: the same sum gives
//   Delta w / eps_a = sum_k g(k) [G_a(k) - V(k) + sum_{t=k+1..T-1} gamma_a^(t-1-k) (gamma_c -
//                     gamma_a) V(t) + gamma_a^(T-1-k) gamma_c V(T)],
// G_a the return discounted by gamma_a: REINFORCE with baseline V on the reward
// r(t) + (gamma_c - gamma_a) V(t). With tau_c < tau_a and V < 0 that added reward is > 0 on
// every step alive: the critic shapes the return by its own V (docs/results.md §5, "A critic
// that pays?").
void check_identity(bool reward_units, int max_steps, bool expect_terminal,
                    double actor_tau_ratio = 1.0) {
  AgentConfig cfg = test::configured(test::toy_agent_config(),
                                     {"critic.step_rule=fixed", "critic.hidden_step=0",
                                      "critic.output_step=0", "critic.readout_init_first=0.7"});
  set_param(cfg, "critic.reward_units", reward_units ? "true" : "false");
  CacParams& cac = cac_of(cfg);
  cac.tau_c = -test::ToyTask::kDt / std::log(0.95);
  ActorParams& actor = cac.actor.actor;
  // == gamma_c bit for bit at ratio 1
  actor.trace_decay = std::exp(-test::ToyTask::kDt / (cac.tau_c * actor_tau_ratio));
  actor.init_weight_range = 0.5;
  actor.noise_std = 0.2;
  actor.learning_rate = 0.3;
  const auto agent_owner = make_ac(cfg, test::ToyTask::kDt, 2, 1, 1234);
  ActorCriticAgent& agent = *agent_owner;
  const double gamma = critic_signal(agent).gamma_c();
  const double gamma_a = actor.trace_decay;
  if (actor_tau_ratio == 1.0) {
    ASSERT_EQ(gamma, gamma_a);
  }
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
    for (int t = T; t >= k + 1; --t) ret = r[static_cast<std::size_t>(t)] + gamma_a * ret;
    if (!reward_units) ret *= 1.0 - gamma;
    double shaping = 0.0;  // sum_{t=k+1..T-1} gamma_a^(t-1-k) (gamma_c - gamma_a) V(t)
    for (int t = T - 1; t >= k + 1; --t)
      shaping = (gamma - gamma_a) * rec[static_cast<std::size_t>(t)].v + gamma_a * shaping;
    const auto& s = rec[static_cast<std::size_t>(k)];
    reinforce += s.g * (ret - s.v + shaping + std::pow(gamma_a, T - 1 - k) * gamma * v_final);
  }
  reinforce *= actor.learning_rate;
  const Eigen::VectorXd update = (agent.actor().output_weights() - w0).row(0).transpose();
  EXPECT_LE((update - reinforce).norm(), 1e-10 * reinforce.norm())
      << "update " << update.transpose() << " reinforce " << reinforce.transpose();
}

TEST(ActorCriticAgent, KimuraKobayashiIdentityTerminatedEpisode) {
  check_identity(true, 100000, true);
}
TEST(ActorCriticAgent, KimuraKobayashiIdentityTruncatedEpisode) { check_identity(true, 20, false); }
TEST(ActorCriticAgent, KimuraKobayashiIdentityNormalizedUnits) {
  check_identity(false, 100000, true);
}

// Unequal decays: the actor's trace three times and a third as long as the critic's.
TEST(ActorCriticAgent, WithUnequalDecaysTheTdErrorAddsTheRewardGammaDifferenceTimesV) {
  check_identity(true, 100000, true, 3.0);
  check_identity(true, 20, false, 1.0 / 3.0);
  check_identity(false, 100000, true, 3.0);
}

// r_int(t) = r(t) + gamma_c V(t) - V(t-1) at every step, 0 at t = 0, V(T) = 0 at a terminal,
// and the actor's traces are cleared at the end of the episode.
TEST(ActorCriticAgent, IntrinsicRewardAtEveryStep) {
  AgentConfig cfg = test::configured(test::toy_agent_config(), {"actor.init_weight_range=0.1"});
  const auto agent_owner = make_ac(cfg, test::ToyTask::kDt, 2, 1, 5);
  ActorCriticAgent& agent = *agent_owner;
  const double gamma = critic_signal(agent).gamma_c();
  EXPECT_DOUBLE_EQ(gamma, std::exp(-0.01 / 0.5));
  double v_prev = 0.0;
  double action = 0.0;
  agent.begin_episode();
  for (int t = 0; t < 20; ++t) {
    const double x[2] = {0.1 * t, -0.05 * t};
    const double r = t == 7 ? 0.5 : 0.0;
    agent.act(x, r, std::span<double>(&action, 1));
    const double expected = t == 0 ? 0.0 : r + gamma * agent.value() - v_prev;
    EXPECT_DOUBLE_EQ(agent.intrinsic_reward(), expected) << "t = " << t;
    v_prev = agent.value();
  }
  const double x[2] = {1.0, 1.0};
  agent.end_episode(x, -1.0, EpisodeEnd::Terminated);
  EXPECT_EQ(agent.value(), 0.0);
  EXPECT_DOUBLE_EQ(agent.intrinsic_reward(), -1.0 - v_prev);
  EXPECT_EQ(agent.actor().output_trace().norm(), 0.0);
}

TEST(ActorCriticAgent, WithoutCriticTheActorGetsTheReward) {
  AgentConfig cfg = test::configured(test::toy_agent_config(), {"critic.kind=none"});
  const auto agent_owner = make_ac(cfg, test::ToyTask::kDt, 2, 1, 7);
  ActorCriticAgent& agent = *agent_owner;
  agent.begin_episode();
  double action = 0.0;
  const double x[2] = {0.2, 0.1};
  agent.act(x, 0.0, std::span<double>(&action, 1));
  agent.act(x, 0.25, std::span<double>(&action, 1));
  EXPECT_EQ(agent.intrinsic_reward(), 0.25);
  EXPECT_EQ(agent.value(), 0.0);
}

// pg: r_int = r - b at every step but the first, through the whole protocol.
TEST(ActorCriticAgent, PgIntrinsicRewardIsRewardMinusBaseline) {
  AgentConfig cfg = test::configured({"algo=pg", "pg_baseline_rate=0.1"});
  const auto agent_owner = make_ac(cfg, 0.01, 2, 1, 3);
  ActorCriticAgent& agent = *agent_owner;
  EXPECT_EQ(agent.algo(), "pg");
  const auto& signal = dynamic_cast<const BaselineSignal&>(agent.signal());
  agent.begin_episode();
  const double x[2] = {0.1, 0.2};
  double action = 0.0;
  double b = 0.0;
  agent.act(x, 0.0, std::span<double>(&action, 1));
  EXPECT_EQ(agent.intrinsic_reward(), 0.0);
  EXPECT_EQ(signal.baseline(), 0.0);  // r(0) is skipped
  for (double r : {0.0, 1.0, -0.5, 0.0}) {
    agent.act(x, r, std::span<double>(&action, 1));
    EXPECT_DOUBLE_EQ(agent.intrinsic_reward(), r - b);
    b += 0.1 * (r - b);
    EXPECT_DOUBLE_EQ(signal.baseline(), b);
  }
  agent.end_episode(x, -1.0, EpisodeEnd::Terminated);
  EXPECT_DOUBLE_EQ(agent.intrinsic_reward(), -1.0 - b);
  EXPECT_EQ(agent.value(), 0.0);
  EXPECT_EQ(agent.actor().output_trace().norm(), 0.0);
}

// Same seed => the same actor initialisation and noise whatever drives it: the first action
// of an episode (before any learning) is identical for pg and cac.
TEST(ActorCriticAgent, SameActorWhateverTheSignal) {
  AgentConfig cfg = test::configured(test::toy_agent_config(), {"actor.init_weight_range=0.5"});
  set_param(cfg, "algo", "pg");
  const auto pg_owner = make_ac(cfg, 0.01, 2, 1, 42);
  ActorCriticAgent& pg = *pg_owner;
  set_param(cfg, "algo", "cac");
  const auto cac_owner = make_ac(cfg, 0.01, 2, 1, 42);
  ActorCriticAgent& cac = *cac_owner;
  EXPECT_EQ((pg.actor().output_weights() - cac.actor().output_weights()).norm(), 0.0);
  const double x[2] = {0.3, -0.4};
  double a = 0, b = 0;
  pg.begin_episode();
  cac.begin_episode();
  pg.act(x, 0.0, std::span<double>(&a, 1));
  cac.act(x, 0.0, std::span<double>(&b, 1));
  EXPECT_EQ(a, b);
}

// With an actor code the actor reads f(x) (its input size is the code's), the critic the
// observation itself: the same critic values as without a code, the actor's input the code.
TEST(ActorCriticAgent, TheActorReadsTheCodeAndTheCriticTheObservation) {
  AgentConfig cfg = test::toy_agent_config();
  const auto plain_owner = make_ac(cfg, 0.01, 2, 1, 7);
  ActorCriticAgent& plain = *plain_owner;
  cfg = test::configured(cfg, {"actor_code.kind=rbf-odd", "actor_code.centres=5"});
  const auto coded_owner = make_ac(cfg, 0.01, 2, 1, 7);
  ActorCriticAgent& coded = *coded_owner;
  const auto code_owner = make_actor_code(cac_of(cfg).actor.code, 2);
  const ActorCode& code = *code_owner;
  EXPECT_EQ(coded.actor().input_dim(), code.dim());
  const double x[2] = {0.3, -0.4};
  double a = 0, b = 0;
  plain.begin_episode();
  coded.begin_episode();
  plain.act(x, 0.0, std::span<double>(&a, 1));
  coded.act(x, 0.0, std::span<double>(&b, 1));
  EXPECT_EQ(plain.value(), coded.value());
  std::vector<double> f(static_cast<std::size_t>(code.dim()));
  code.encode(x, f);
  const Eigen::VectorXd& z = coded.actor().last_output_input();
  ASSERT_EQ(z.size(), code.dim());
  for (Eigen::Index i = 0; i < z.size(); ++i) EXPECT_EQ(z[i], f[static_cast<std::size_t>(i)]);
}

// With the prefix code the actor reads the first input only, the critic both: the critic's value
// is the code-free agent's bit for bit, the actor's input is x_0 exactly, and changing x_1 (seen
// by the critic only) changes the value but not the action's mean input.
TEST(ActorCriticAgent, WithAPrefixCodeTheActorReadsTheFirstInputsAndTheCriticAll) {
  AgentConfig cfg = test::toy_agent_config();
  const auto plain_owner = make_ac(cfg, 0.01, 2, 1, 7);
  ActorCriticAgent& plain = *plain_owner;
  cfg = test::configured(cfg, {"actor_code.kind=prefix", "actor_code.inputs=1"});
  const auto coded_owner = make_ac(cfg, 0.01, 2, 1, 7);
  ActorCriticAgent& coded = *coded_owner;
  EXPECT_EQ(coded.actor().input_dim(), 1);
  const double x[2] = {0.3, -0.4};
  double a = 0, b = 0;
  plain.begin_episode();
  coded.begin_episode();
  plain.act(x, 0.0, std::span<double>(&a, 1));
  coded.act(x, 0.0, std::span<double>(&b, 1));
  EXPECT_EQ(plain.value(), coded.value());
  const Eigen::VectorXd& z = coded.actor().last_output_input();
  ASSERT_EQ(z.size(), 1);
  EXPECT_EQ(z[0], x[0]);
}

// The failure step's scale f (agent.actor.failure_step_scale) at the protocol's ends. At a
// failure (EpisodeEnd::Terminated) the actor's last update is exactly w + (epsilon_a f) r_int e
// with the traces before the end, so f = 0 leaves every actor weight unchanged; a time-out's
// last update is unscaled. The signal is untouched: r_int and the critic's terminal update (its
// whole saved state) are those of the unscaled agent f = 1 on the same steps. For cac, pg and
// the critic-off actor.
TEST(ActorCriticAgent, TheFailureStepScaleScalesOnlyTheActorsStepAtAFailure) {
  for (const char* setting : {"critic_kind=cascade", "algo=pg", "critic_kind=none"}) {
    for (const char* f_text : {"0", "0.25", "0.5", "1"}) {
      const double f = std::stod(f_text);
      AgentConfig base = test::configured(test::toy_agent_config(),
                                          {"actor.init_weight_range=0.3", "actor.hidden_units=2",
                                           "actor.noise_std=0.3", "actor.learning_rate=0.5"});
      apply_setting(base, setting);
      AgentConfig scaled = base;
      set_param(scaled, "actor.failure_step_scale", f_text);
      const auto a_owner = make_ac(scaled, test::ToyTask::kDt, 2, 1, 77);
      const auto r_owner = make_ac(base, test::ToyTask::kDt, 2, 1, 77);
      ActorCriticAgent& a = *a_owner;
      ActorCriticAgent& ref = *r_owner;
      const double eps = a.actor().params().learning_rate;
      Rng draws(78);
      double action = 0.0;
      for (int episode = 0; episode < 4; ++episode) {
        const EpisodeEnd end = episode % 2 == 0 ? EpisodeEnd::Terminated : EpisodeEnd::Truncated;
        for (ActorCriticAgent* agent : {&a, &ref}) agent->begin_episode();
        Rng obs_draws = draws.split();
        for (int t = 0; t < 30; ++t) {
          const double x[2] = {obs_draws.uniform(-1, 1), obs_draws.uniform(-1, 1)};
          a.act(x, 0.0, std::span<double>(&action, 1));
          ref.act(x, 0.0, std::span<double>(&action, 1));
        }
        const RowMatrix wo = a.actor().output_weights(), wh = a.actor().hidden_weights();
        const RowMatrix eo = a.actor().output_trace(), eh = a.actor().hidden_trace();
        const double x_end[2] = {0.9, -0.4};
        a.end_episode(x_end, end == EpisodeEnd::Terminated ? -1.0 : 0.2, end);
        ref.end_episode(x_end, end == EpisodeEnd::Terminated ? -1.0 : 0.2, end);
        const double r = a.intrinsic_reward();
        ASSERT_NE(r, 0.0) << setting;
        const double step = end == EpisodeEnd::Terminated ? (eps * f) * r : eps * r;
        ASSERT_EQ(a.actor().output_weights(), RowMatrix(wo + step * eo)) << setting << " f " << f;
        ASSERT_EQ(a.actor().hidden_weights(), RowMatrix(wh + step * eh)) << setting << " f " << f;
        if (end == EpisodeEnd::Terminated && f == 0.0) {
          ASSERT_EQ(a.actor().output_weights(), wo) << setting;
          ASSERT_EQ(a.actor().hidden_weights(), wh) << setting;
        }
        if (episode == 0) {  // until the first failure both agents ran the same steps
          EXPECT_EQ(r, ref.intrinsic_reward()) << setting;
          nlohmann::json sa = a.to_json(), sr = ref.to_json();
          for (nlohmann::json* j : {&sa, &sr}) {
            j->erase("config");
            (*j)["state"].erase("actor");
          }
          EXPECT_EQ(sa.dump(), sr.dump()) << setting << " f " << f;
          if (f == 1.0) {
            EXPECT_EQ(a.to_json().dump(), ref.to_json().dump()) << setting;
          } else {
            EXPECT_NE(a.actor().output_weights(), ref.actor().output_weights()) << setting;
          }
        }
      }
    }
  }
}

// Smoke test of the whole loop with the cart-pole-like configuration on the toy unstable task
// (not a result): success = 3 consecutive 10 s episodes, within 2000 episodes. Measured: 10/10
// seeds (median ~8 episodes); asserting >= 8/10 leaves room for the heavy tail of spec §5.
TEST(ActorCriticAgent, LearnsTheToyBalancingTask) {
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const AgentConfig cfg = test::toy_agent_config();
    const auto agent_owner = make_ac(cfg, test::ToyTask::kDt, 2, 1, seed);
    ActorCriticAgent& agent = *agent_owner;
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

// The step schedule "caught" (agent.actor.step_schedule) reads the learner's own signal: the
// episode's return r(1) + ... + r(T), the rewards that came with its steps and with its end,
// not the reward handed in with the first observation (there is no action before it). The
// latch is set at the end of the first episode whose return reaches catch_return, so that
// episode's every update, its last included, is the old step; from the next episode on the
// actor's step is caught_learning_rate (w <- w + eps' r_int e). Until the catch the agent is bit
// for bit the constant-schedule agent (all of its saved state but the latch and the return). A
// mid-episode save carries the return, so a restored agent catches at the same end. For cac,
// pg and the critic-off actor.
TEST(ActorCriticAgent, TheCaughtScheduleLatchesOnTheEpisodesOwnReturn) {
  for (const char* setting : {"critic_kind=cascade", "algo=pg", "critic_kind=none"}) {
    AgentConfig base = test::configured(test::toy_agent_config(),
                                        {"actor.init_weight_range=0.3", "actor.hidden_units=2",
                                         "actor.noise_std=0.3", "actor.learning_rate=0.5"});
    apply_setting(base, setting);
    AgentConfig sched = base;
    set_param(sched, "actor.step_schedule", "caught");
    set_param(sched, "actor.catch_return", "2.5");
    set_param(sched, "actor.caught_learning_rate", "0.125");
    const auto a_owner = make_ac(sched, test::ToyTask::kDt, 2, 1, 77);
    const auto r_owner = make_ac(base, test::ToyTask::kDt, 2, 1, 77);
    ActorCriticAgent& a = *a_owner;
    ActorCriticAgent& ref = *r_owner;
    std::unique_ptr<Agent> restored;
    // Per episode: the reward of every step after the first, and of the end. Returns 30 * 0.05
    // + 0.9 = 2.4 (just short), then 2.4 with 100 at t = 0 (which is no step's reward), then
    // 30 * 0.05 + 1.0 = 2.5 (the catch), then 0.
    const double step_reward[] = {0.05, 0.05, 0.05, 0.0};
    const double first_reward[] = {0.0, 100.0, 0.0, 0.0};
    const double end_reward[] = {0.9, 0.9, 1.0, 0.0};
    Rng draws(78);
    double action = 0.0;
    for (int episode = 0; episode < 4; ++episode) {
      for (ActorCriticAgent* agent : {&a, &ref}) agent->begin_episode();
      Rng obs_draws = draws.split();
      for (int t = 0; t <= 30; ++t) {
        const double x[2] = {obs_draws.uniform(-1, 1), obs_draws.uniform(-1, 1)};
        const double r = t == 0 ? first_reward[episode] : step_reward[episode];
        const RowMatrix wo = a.actor().output_weights(), eo = a.actor().output_trace();
        if (episode == 2 && t == 15) {  // save mid-episode; the copy runs on beside a
          restored = agent_from_json(a.to_json());
        }
        a.act(x, r, std::span<double>(&action, 1));
        if (restored) {
          double action2 = 0.0;
          restored->act(x, r, std::span<double>(&action2, 1));
          ASSERT_EQ(action2, action) << setting;
        }
        if (episode < 3) {
          ref.act(x, r, std::span<double>(&action, 1));
          ASSERT_EQ(a.actor().output_weights(), ref.actor().output_weights()) << setting;
        } else if (t > 0) {  // after the catch: the caught step
          ASSERT_EQ(a.actor().output_weights(), RowMatrix(wo + (0.125 * a.intrinsic_reward()) * eo))
              << setting << " t " << t;
        }
      }
      const double x_end[2] = {0.9, -0.4};
      a.end_episode(x_end, end_reward[episode], EpisodeEnd::Truncated);
      if (restored) restored->end_episode(x_end, end_reward[episode], EpisodeEnd::Truncated);
      if (episode < 3) {
        ref.end_episode(x_end, end_reward[episode], EpisodeEnd::Truncated);
        ASSERT_EQ(a.actor().output_weights(), ref.actor().output_weights()) << setting;
      }
      EXPECT_EQ(a.actor().caught(), episode >= 2) << setting << " episode " << episode;
      if (restored) {
        EXPECT_EQ(restored->to_json().dump(), a.to_json().dump()) << setting;
      }
      if (episode < 2) {
        nlohmann::json sa = a.to_json(), sr = ref.to_json();
        sa.erase("config");
        sr.erase("config");
        EXPECT_FALSE(sa["state"]["actor"]["caught"].get<bool>());
        sa["state"]["actor"].erase("caught");
        sa["state"]["episode"].erase("return");
        EXPECT_EQ(sa.dump(), sr.dump()) << setting;
      }
    }
    EXPECT_EQ(a.actor().step(), 0.125);
    EXPECT_FALSE(ref.to_json()["state"]["actor"].contains("caught"));
    EXPECT_FALSE(ref.to_json()["state"]["episode"].contains("return"));
  }
}

}  // namespace
}  // namespace cac::core

// Tests of the agent's configuration: defaults, validation, the effective critic parameters,
// the typed choices, and base/params.h on the learner's parameter structs (--set access, JSON
// round trip, unknown keys and bad values rejected with the key named).
#include "core/agent_config.h"

#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "base/error.h"
#include "base/params.h"
#include "core/agent.h"
#include "core/cascade_critic.h"

namespace cac::core {
namespace {

// Core's defaults: the cart-pole prototype's actor and coupling (spec §5); the critic's own
// defaults are the reference two-cue values (the cart-pole's are a task preset).
TEST(AgentConfig, Defaults) {
  const AgentConfig cfg;
  EXPECT_EQ(cfg.algo, Algo::Cac);
  EXPECT_EQ(cfg.critic_kind, CriticKind::Cascade);
  EXPECT_EQ(cfg.tau_c, 0.5);
  EXPECT_EQ(cfg.pg_baseline_rate, 1e-3);
  EXPECT_EQ(cfg.actor.hidden_units, 0);
  EXPECT_FALSE(cfg.actor.bias_input);
  EXPECT_EQ(cfg.actor.init_weight_range, 0.0);
  EXPECT_EQ(cfg.actor.noise_std, 0.05);
  EXPECT_EQ(cfg.actor.trace_decay, 0.95);
  EXPECT_EQ(cfg.actor.learning_rate, 1.0);
  EXPECT_EQ(cfg.actor.activation, Activation::Tanh);
  EXPECT_EQ(params_to_json(cfg.critic), params_to_json(CascadeCriticParams{}));
  EXPECT_EQ(cfg.critic_step_rule, CriticStepRule::DtScaled);
  const auto eff = effective_critic_params(cfg, 0.01);
  EXPECT_DOUBLE_EQ(eff.hidden_step, 1e-2 * (1 - std::exp(-0.02)));
  EXPECT_EQ(eff.output_step, eff.hidden_step);  // critic_readout_step_ratio = 1
  EXPECT_EQ(cfg.critic.tail_gain_max, 0.0);     // unbounded first-order tail by default
  cfg.validate();
}

TEST(AgentConfig, ReadoutStepRatioScalesOnlyTheReadout) {
  AgentConfig cfg;
  EXPECT_EQ(cfg.critic_readout_step_ratio, 1.0);
  apply_setting(cfg, "critic_readout_step_ratio=0.25");
  const auto eff = effective_critic_params(cfg, 0.02);
  const double eps = 1e-2 * (1 - std::exp(-0.04)) * 2.0;
  EXPECT_DOUBLE_EQ(eff.hidden_step, eps);
  EXPECT_DOUBLE_EQ(eff.output_step, 0.25 * eps);
  cfg.critic_readout_step_ratio = -1.0;
  EXPECT_THROW(cfg.validate(), UsageError);
}

// critic.bootstrap_lambda is lambda per bootstrap_dt_ref seconds: per step lambda^(dt/dt_ref),
// so the bootstrap time constant tau_lambda = -dt/ln(lambda_step) is the same at every dt;
// lambda = 1 stays exactly 1 (no bootstrapping) and 0 stays 0. Out-of-range values name the key.
TEST(AgentConfig, BootstrapLambdaIsReadPerReferencePeriod) {
  AgentConfig cfg;
  EXPECT_EQ(cfg.critic.bootstrap_lambda, 1.0);
  EXPECT_EQ(cfg.critic.bootstrap_dt_ref, 0.02);
  for (double dt : {0.02, 0.01, 0.005, 0.0025}) {
    EXPECT_EQ(effective_critic_params(cfg, dt).bootstrap_lambda, 1.0) << dt;
  }
  apply_setting(cfg, "critic.bootstrap_lambda=0.9");
  const double tau_lambda = -0.02 / std::log(0.9);  // [s]
  for (double dt : {0.02, 0.01, 0.005, 0.0025}) {
    const double per_step = effective_critic_params(cfg, dt).bootstrap_lambda;
    EXPECT_NEAR(-dt / std::log(per_step), tau_lambda, 1e-12 * tau_lambda) << dt;
  }
  EXPECT_DOUBLE_EQ(effective_critic_params(cfg, 0.02).bootstrap_lambda, 0.9);
  apply_setting(cfg, "critic.bootstrap_lambda=0");
  EXPECT_EQ(effective_critic_params(cfg, 0.005).bootstrap_lambda, 0.0);
  for (const char* bad : {"critic.bootstrap_lambda=1.5", "critic.bootstrap_lambda=-0.1",
                          "critic.bootstrap_dt_ref=0"}) {
    AgentConfig c;
    apply_setting(c, bad);
    try {
      c.validate();
      ADD_FAILURE() << bad << " accepted";
    } catch (const UsageError& e) {
      const std::string key = std::string(bad).substr(0, std::string(bad).find('='));
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

TEST(AgentConfig, SetKeysAndValidationNameTheKey) {
  AgentConfig cfg;
  apply_setting(cfg, "actor.noise_std=0.1");
  apply_setting(cfg, "critic.hidden_units=3");
  apply_setting(cfg, "critic_kind=linear");
  EXPECT_EQ(cfg.actor.noise_std, 0.1);
  EXPECT_EQ(cfg.critic.hidden_units, 3);
  EXPECT_EQ(cfg.critic_kind, CriticKind::Linear);
  auto message = [](const AgentConfig& c) {
    try {
      c.validate();
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, std::string>>{{"tau_c", "0"},
                                                        {"critic_step_dt_ref", "-1"},
                                                        {"pg_baseline_rate", "2"},
                                                        {"actor.trace_decay", "1.5"},
                                                        {"actor.learning_rate", "-1"},
                                                        {"critic.hidden_units", "0"},
                                                        {"tau_a", "0"},
                                                        {"tau_n", "-1"},
                                                        {"pg_baseline_rate_per_s", "-1"},
                                                        {"actor.noise_correlation", "1"}}) {
    AgentConfig c;
    set_param(c, key, value);
    EXPECT_NE(message(c).find(key), std::string::npos) << key << ": " << message(c);
    EXPECT_THROW(make_agent(c, 0.01, 2, 1, 1), UsageError);
  }
  const AgentConfig defaults;
  EXPECT_THROW(make_agent(defaults, 0.0, 2, 1, 1), UsageError);
  EXPECT_THROW(make_agent(defaults, 0.01, 0, 1, 1), UsageError);
}

// A closed set of choices is an enum: a bad name is refused where it is read (--set or JSON),
// with the key, the value and the choices, in the text the CLI printed before they were typed.
TEST(AgentConfig, UnknownChoicesAreRefusedWithTheirKeyAndChoices) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"algo=dqn", "algo: unknown algorithm 'dqn' (expected cac | pg | asace)"},
      {"critic_kind=tabular",
       "critic_kind: unknown critic 'tabular' (expected cascade | linear | none | coded)"},
      {"critic_step_rule=magic",
       "critic_step_rule: unknown rule 'magic' (expected dt-scaled | fixed)"},
      {"critic.activation=relu",
       "critic.activation: activation: unknown name 'relu' (expected rational-tanh | tanh)"},
      {"actor.activation=relu",
       "actor.activation: activation: unknown name 'relu' (expected rational-tanh | tanh)"}};
  for (const auto& [assignment, expected] : cases) {
    AgentConfig cfg;
    try {
      apply_setting(cfg, assignment);
      FAIL() << assignment;
    } catch (const UsageError& e) {
      EXPECT_EQ(std::string(e.what()), expected);
    }
    const auto eq = assignment.find('=');
    nlohmann::json j = nlohmann::json::object();
    const std::string key = assignment.substr(0, eq);
    const std::string value = assignment.substr(eq + 1);
    if (const auto dot = key.find('.'); dot != std::string::npos) {
      j[key.substr(0, dot)][key.substr(dot + 1)] = value;
    } else {
      j[key] = value;
    }
    try {
      params_from_json(cfg, j);
      FAIL() << j.dump();
    } catch (const UsageError& e) {
      EXPECT_EQ(std::string(e.what()), expected);
    }
  }
  AgentConfig cfg;
  apply_setting(cfg, "critic_step_rule=fixed");
  apply_setting(cfg, "algo=pg");
  EXPECT_EQ(cfg.critic_step_rule, CriticStepRule::Fixed);
  EXPECT_EQ(params_to_json(cfg)["algo"], "pg");
}

TEST(Params, SetParamReachesNestedKeys) {
  AgentConfig cfg;
  set_param(cfg, "critic.hidden_units", "4");
  set_param(cfg, "actor.bias_input", "true");
  set_param(cfg, "tau_c", "0.25");
  set_param(cfg, "critic.activation", "tanh");
  EXPECT_EQ(cfg.critic.hidden_units, 4);
  EXPECT_TRUE(cfg.actor.bias_input);
  EXPECT_EQ(cfg.tau_c, 0.25);
  EXPECT_EQ(cfg.critic.activation, Activation::Tanh);
}

TEST(Params, BadKeysAndValuesNameTheKey) {
  AgentConfig cfg;
  auto message = [&](std::string_view assignment) {
    try {
      apply_setting(cfg, assignment);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("critic.no_such=1").find("critic.no_such"), std::string::npos);
  EXPECT_NE(message("actor.noise_std=abc").find("actor.noise_std"), std::string::npos);
  EXPECT_NE(message("critic.hidden_units=2.5").find("critic.hidden_units"), std::string::npos);
  EXPECT_NE(message("actor.bias_input=maybe").find("actor.bias_input"), std::string::npos);
  EXPECT_NE(message("tau_c").find("KEY=VALUE"), std::string::npos);
}

TEST(Params, JsonRoundTripOfEveryStruct) {
  AgentConfig cfg;
  apply_setting(cfg, "actor.noise_std=0.125");
  apply_setting(cfg, "critic.ridge=0.01");
  apply_setting(cfg, "algo=pg");
  const nlohmann::json j = params_to_json(cfg);
  EXPECT_EQ(j["actor"]["noise_std"], 0.125);
  EXPECT_EQ(j["critic"]["ridge"], 0.01);
  AgentConfig back;
  params_from_json(back, nlohmann::json::parse(j.dump()));
  EXPECT_EQ(params_to_json(back), j);

  CascadeCriticParams c;
  c.hidden_step = 3e-5;
  CascadeCriticParams c2;
  params_from_json(c2, params_to_json(c));
  EXPECT_EQ(c2.hidden_step, 3e-5);
  ActorParams a;
  a.hidden_units = 2;
  ActorParams a2;
  params_from_json(a2, params_to_json(a));
  EXPECT_EQ(a2.hidden_units, 2);
}

TEST(Params, JsonRejectsUnknownKeysAndWrongTypes) {
  AgentConfig cfg;
  EXPECT_THROW(params_from_json(cfg, nlohmann::json{{"actor", {{"typo", 1}}}}), UsageError);
  EXPECT_THROW(params_from_json(cfg, nlohmann::json{{"tau_c", "fast"}}), UsageError);
  EXPECT_THROW(params_from_json(cfg, nlohmann::json{{"critic", 3}}), UsageError);
}

TEST(Params, EveryKeyIsDocumented) {
  AgentConfig cfg;
  const auto keys = param_keys(cfg);
  EXPECT_GT(keys.size(), 20U);
  for (const auto& [key, doc] : keys) EXPECT_FALSE(doc.empty()) << key;
}

// ---- The continuous-time parametrization (docs/learner.md §3.1) ----

TEST(AgentConfig, ContinuousRuleDerivesTheActorsPerStepConstants) {
  AgentConfig cfg;
  EXPECT_EQ(cfg.actor_time_rule, ActorTimeRule::PerStep);
  cfg.actor.trace_decay = 0.9;
  cfg.actor.noise_correlation = 0.3;
  EXPECT_EQ(params_to_json(effective_actor_params(cfg, 0.01)), params_to_json(cfg.actor));
  EXPECT_EQ(effective_pg_baseline_rate(cfg, 0.01), cfg.pg_baseline_rate);
  cfg.actor_time_rule = ActorTimeRule::Continuous;
  cfg.tau_a = 0.5;
  cfg.tau_n = 0.1;
  cfg.pg_baseline_rate_per_s = 0.2;
  const ActorParams a = effective_actor_params(cfg, 0.02);
  EXPECT_DOUBLE_EQ(a.trace_decay, std::exp(-0.04));
  EXPECT_DOUBLE_EQ(a.noise_correlation, std::exp(-0.2));
  EXPECT_EQ(a.learning_rate, cfg.actor.learning_rate);  // per step at every dt (§3.1)
  EXPECT_EQ(a.noise_std, cfg.actor.noise_std);          // the OU process's stationary std
  EXPECT_NEAR(effective_pg_baseline_rate(cfg, 0.02), 1 - std::exp(-0.004), 1e-15);
  cfg.tau_n = 0.0;
  EXPECT_EQ(effective_actor_params(cfg, 0.02).noise_correlation, 0.0);  // white
  EXPECT_THROW(effective_actor_params(cfg, 0.0), UsageError);
}

// The rule is a named choice (the bad values of tau_a, tau_n and pg_baseline_rate_per_s are in
// SetKeysAndValidationNameTheKey).
TEST(AgentConfig, ActorTimeRuleIsANamedChoice) {
  AgentConfig cfg;
  EXPECT_THROW(set_param(cfg, "actor_time_rule", "hourly"), UsageError);
  set_param(cfg, "actor_time_rule", "continuous");
  EXPECT_EQ(cfg.actor_time_rule, ActorTimeRule::Continuous);
}

// A test plant in seconds for the actor: a fixed observation z ~ N(kObsMean, kObsStd^2) per
// episode (so the state distribution does not depend on the policy), a position y' = a
// (a in [-1, 1]) from y(0) = 0, and the reward rate z y, paid as z y dt per step: the gradient
// is nonzero at w = 0 and no reward is independent of the actions (a low-variance estimate).
constexpr double kObsMean = 1.0;
constexpr double kObsStd = 0.5;
constexpr double kStartStd = 0.5;   // [1] the critic's state path x(0) ~ N(0, kStartStd^2)
constexpr double kHorizon = 1.0;    // [s] of simulated experience per replicate
constexpr double kCoarseDt = 0.02;  // [s]; the fine one is kCoarseDt / 4
constexpr double kZ = 4.5;          // Monte-Carlo tolerance in standard errors

struct MeanAndSe {
  double mean, se;
};

MeanAndSe mean_and_se(int n, const std::function<double(int)>& sample) {
  double s1 = 0, s2 = 0;
  for (int i = 0; i < n; ++i) {
    const double v = sample(i);
    s1 += v;
    s2 += v * v;
  }
  const double m = s1 / n;
  return {m, std::sqrt(std::max(0.0, s2 / n - m * m) / (n - 1))};
}

// The actor's output weight change over kHorizon seconds of one episode (truncated).
double actor_weight_change(const AgentConfig& cfg, double dt, std::uint64_t seed, double z) {
  auto agent = make_agent(cfg, dt, 1, 1, seed);
  auto weight = [&] {
    return agent->to_json()["state"]["actor"]["output_weights"]["data"][0].get<double>();
  };
  const double w0 = weight();
  const int steps = static_cast<int>(std::lround(kHorizon / dt));
  double y = 0.0, a = 0.0, r = 0.0;
  agent->begin_episode();
  for (int t = 0; t < steps; ++t) {
    agent->act(std::span<const double>(&z, 1), r, std::span<double>(&a, 1));
    y += a * dt;
    r = z * y * dt;
  }
  agent->end_episode(std::span<const double>(&z, 1), r, EpisodeEnd::Truncated);
  return weight() - w0;
}

MeanAndSe mean_actor_change(const AgentConfig& cfg, double dt, int n) {
  return mean_and_se(n, [&](int i) {
    Rng obs(derive_seed(99, {static_cast<std::uint64_t>(i)}));
    return actor_weight_change(cfg, dt, 1000 + static_cast<std::uint64_t>(i),
                               kObsMean + kObsStd * obs.normal());
  });
}

void expect_agree(const MeanAndSe& a, const MeanAndSe& b, const std::string& what) {
  const double se = std::hypot(a.se, b.se);
  EXPECT_GT(std::fabs(a.mean), 6 * a.se) << what << ": no signal to compare";
  EXPECT_LE(std::fabs(a.mean - b.mean), kZ * se)
      << what << ": " << a.mean << " +- " << a.se << " vs " << b.mean << " +- " << b.se;
}

AgentConfig continuous_actor(Algo algo, double tau_n) {
  AgentConfig cfg;
  cfg.algo = algo;
  cfg.critic_kind = CriticKind::None;  // r_int = r: the actor's rule alone
  cfg.critic.reward_units = true;      // else r_int = (1 - gamma_c) r, a factor ~ dt/tau_c
  cfg.actor_time_rule = ActorTimeRule::Continuous;
  cfg.tau_a = 0.3;
  cfg.tau_n = tau_n;
  cfg.actor.noise_std = 0.2;
  cfg.actor.learning_rate = 1.0;
  return cfg;
}

// The expected actor weight change over one second of experience is the same at dt and dt/4
// under the continuous rule, for white and OU noise, with the reward itself (cac, no critic)
// and with the PG baseline; under the per-step rule (gamma_a fixed per step) it is not.
TEST(TimeInvariance, ActorMeanWeightChangePerSecondDoesNotDependOnDt) {
  constexpr int kReplicates = 4000;
  for (const Algo algo : {Algo::Cac, Algo::Pg}) {
    for (const double tau_n : {0.0, 0.1}) {
      const AgentConfig cfg = continuous_actor(algo, tau_n);
      const std::string what =
          std::string(enum_name(algo)) + (tau_n > 0 ? ", OU noise" : ", white noise");
      expect_agree(mean_actor_change(cfg, kCoarseDt, kReplicates),
                   mean_actor_change(cfg, kCoarseDt / 4, kReplicates), what);
    }
  }
  AgentConfig per_step = continuous_actor(Algo::Cac, 0.1);
  per_step.actor_time_rule = ActorTimeRule::PerStep;
  per_step.actor.trace_decay = std::exp(-kCoarseDt / per_step.tau_a);
  per_step.actor.noise_correlation = std::exp(-kCoarseDt / per_step.tau_n);
  const MeanAndSe coarse = mean_actor_change(per_step, kCoarseDt, kReplicates);
  const MeanAndSe fine = mean_actor_change(per_step, kCoarseDt / 4, kReplicates);
  EXPECT_GT(std::fabs(coarse.mean - fine.mean), kZ * std::hypot(coarse.se, fine.se))
      << "the test cannot tell per-step constants from continuous ones";
}

// The cascade critic's weight change over one second of a fixed state process
// (x' = -x from x0 ~ N(0, kStartStd^2), reward rate -x^2) under the dt-scaled step rule and
// gamma_c = exp(-dt/tau_c): the same at dt and dt/4, readout and hidden weights alike.
Eigen::VectorXd critic_weights(const CascadeCritic& c) {
  const RowMatrix h = c.hidden_weights();
  const Eigen::VectorXd& o = c.readout_weights();
  Eigen::VectorXd w(h.size() + o.size());
  w << Eigen::Map<const Eigen::VectorXd>(h.data(), h.size()), o;
  return w;
}

Eigen::VectorXd critic_weight_change(const AgentConfig& cfg, double dt, double x0) {
  const CascadeCriticParams p = effective_critic_params(cfg, dt);
  Rng rng(7);  // the same initial critic at every dt and in every replicate
  CascadeCritic critic(p, 1, rng);
  const Eigen::VectorXd before = critic_weights(critic);
  const int steps = static_cast<int>(std::lround(kHorizon / dt));
  double r = 0.0;
  for (int t = 0; t < steps; ++t) {
    const double x = x0 * std::exp(-t * dt);
    critic.step(std::span<const double>(&x, 1), r);
    const double next = x0 * std::exp(-(t + 1) * dt);
    r = -next * next * dt;
  }
  critic.truncate();
  return critic_weights(critic) - before;
}

TEST(TimeInvariance, CriticMeanWeightChangePerSecondDoesNotDependOnDt) {
  constexpr int kReplicates = 400;
  AgentConfig cfg;
  cfg.critic.hidden_units = 3;
  cfg.critic.hidden_init_range = 1.0;
  cfg.critic.bias_input = 1.0;
  cfg.critic.reward_units = true;
  cfg.critic.activation = Activation::Tanh;
  auto changes = [&](double dt) {
    std::vector<Eigen::VectorXd> out;
    for (int i = 0; i < kReplicates; ++i) {
      Rng start(derive_seed(98, {static_cast<std::uint64_t>(i)}));
      out.push_back(critic_weight_change(cfg, dt, kStartStd * start.normal()));
    }
    return out;
  };
  const auto coarse = changes(kCoarseDt), fine = changes(kCoarseDt / 4);
  int compared = 0;
  const auto n_weights = static_cast<int>(coarse[0].size());
  for (int k = 0; k < n_weights; ++k) {
    auto at = [&](const std::vector<Eigen::VectorXd>& v) {
      return mean_and_se(kReplicates, [&](int i) { return v[static_cast<std::size_t>(i)][k]; });
    };
    const MeanAndSe c = at(coarse), f = at(fine);
    if (std::fabs(c.mean) < 6 * c.se) continue;  // this weight does not move on average
    ++compared;
    expect_agree(c, f, "critic weight " + std::to_string(k));
  }
  EXPECT_GE(compared, n_weights / 2);
}

}  // namespace
}  // namespace cac::core

// Tests of the agent's configuration as a tree of variants: defaults, the keys each algorithm,
// critic, code and rule owns, the messages that name the owner of a key a run did not choose,
// 0.2.0's names, validation, JSON round trips, and the continuous-time rule's invariance.
#include "cac/core/agent_config.h"

#include <cmath>
#include <functional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "cac/base/error.h"
#include "cac/base/params.h"
#include "cac/core/agent.h"
#include "cac/core/algos/cac.h"
#include "cac/core/algos/pg.h"
#include "cac/core/algos/registry.h"
#include "cac/core/critics/cascade_critic.h"
#include "cac/core/critics/registry.h"
#include "toy_task.h"

namespace cac::core {
namespace {

using test::configured;

std::set<std::string> keys(const AgentConfig& cfg) {
  std::set<std::string> out;
  for (const auto& [key, doc] : param_keys(cfg)) out.insert(key);
  return out;
}

// The refusal of a --set, or "accepted".
std::string refusal(AgentConfig cfg, const std::string& assignment) {
  try {
    apply_setting(cfg, assignment);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "accepted";
}

// Core's defaults: the cart-pole prototype's actor and coupling (spec §5); the critic's own
// defaults are the reference two-cue values (the cart-pole's are a task preset), its steps
// dt-scaled under cac.
TEST(AgentConfig, Defaults) {
  const AgentConfig cfg;
  EXPECT_EQ(cfg.algo_name(), "cac");
  const CacParams& cac = cfg.algo.as<CacParams>();
  EXPECT_EQ(cac.critic.name(), "cascade");
  EXPECT_EQ(cac.tau_c, 0.5);
  EXPECT_EQ(cac.actor.code.name(), "none");
  const ActorParams& a = cac.actor.actor;
  EXPECT_EQ(a.hidden_units, 0);
  EXPECT_FALSE(a.bias_input);
  EXPECT_EQ(a.init_weight_range, 0.0);
  EXPECT_EQ(a.noise_std, 0.05);
  EXPECT_EQ(a.trace_decay, 0.95);
  EXPECT_EQ(a.learning_rate, 1.0);
  EXPECT_EQ(a.activation, Activation::Tanh);
  EXPECT_EQ(a.time_rule, ActorTimeRule::PerStep);
  CascadeCriticParams reference;
  reference.trace.step_rule = StepRule::DtScaled;
  EXPECT_EQ(params_to_json(cac.critic.as<CascadeCriticParams>()), params_to_json(reference));
  EXPECT_EQ(reference.trace.tail_gain_max, 0.0);  // unbounded first-order tail by default
  cfg.validate();
  const AgentConfig pg = configured({"algo=pg"});
  EXPECT_EQ(pg.algo.as<PgParams>().baseline_rate, 1e-3);
}

// Each algorithm's keys are its own: cac's critic and tau_c, pg's baseline, asace's pair; the
// actor's rule owns its constants, the step rule the critic's steps, the code kind its keys.
TEST(AgentConfig, OnlyTheChosenAlternativesKeysExist) {
  const auto cac = keys(AgentConfig{});
  for (const char* k :
       {"algo", "tau_c", "critic.kind", "critic.hidden_units", "critic.step_rule",
        "critic.step_coef", "actor.time_rule", "actor.trace_decay", "actor_code.kind"}) {
    EXPECT_TRUE(cac.count(k)) << k;
  }
  for (const char* k : {"critic.hidden_step", "critic.gamma", "critic_kind", "pg_baseline_rate",
                        "asace.alpha", "actor.tau_a", "actor_code.centres"}) {
    EXPECT_FALSE(cac.count(k)) << k;
  }
  const auto pg = keys(configured({"algo=pg"}));
  EXPECT_TRUE(pg.count("pg_baseline_rate"));
  EXPECT_FALSE(pg.count("tau_c"));
  EXPECT_FALSE(pg.count("critic.kind"));
  const auto asace = keys(configured({"algo=asace"}));
  EXPECT_EQ(asace.count("asace.alpha"), 1U);
  EXPECT_FALSE(asace.count("actor.noise_std"));
  const auto linear = keys(configured({"critic.kind=linear"}));
  EXPECT_TRUE(linear.count("critic.tail_gain_max"));  // the linear critic bounds its tail too
  EXPECT_FALSE(linear.count("critic.hidden_units"));
  const auto continuous = keys(configured({"algo=pg", "actor.time_rule=continuous"}));
  EXPECT_TRUE(continuous.count("actor.tau_a") && continuous.count("pg_baseline_rate_per_s"));
  EXPECT_FALSE(continuous.count("actor.trace_decay") || continuous.count("pg_baseline_rate"));
  EXPECT_TRUE(keys(configured({"critic.step_rule=fixed"})).count("critic.hidden_step"));
  EXPECT_TRUE(keys(configured({"actor_code.kind=prefix"})).count("actor_code.inputs"));
}

// A key of an alternative the configuration did not choose is refused with the owner named.
TEST(AgentConfig, AKeyOfAnotherAlternativeNamesItsOwner) {
  const AgentConfig linear = configured({"critic.kind=linear"});
  EXPECT_EQ(refusal(linear, "critic.hidden_units=3"),
            "--set: critic.hidden_units belongs to critic.kind=cascade; this run has kind=linear");
  const AgentConfig pg = configured({"algo=pg"});
  EXPECT_EQ(refusal(pg, "critic.hidden_units=3"),
            "--set: critic.hidden_units belongs to algo=cac; this run has algo=pg");
  EXPECT_EQ(refusal(pg, "tau_c=1"), "--set: tau_c belongs to algo=cac; this run has algo=pg");
  EXPECT_EQ(refusal(AgentConfig{}, "pg_baseline_rate=0.1"),
            "--set: pg_baseline_rate belongs to algo=pg; this run has algo=cac");
  EXPECT_EQ(refusal(AgentConfig{}, "critic.hidden_step=0.1"),
            "--set: critic.hidden_step belongs to critic.step_rule=fixed; this run has "
            "step_rule=dt-scaled");
  EXPECT_EQ(refusal(AgentConfig{}, "actor_code.centres=5"),
            "--set: actor_code.centres belongs to actor_code.kind=rbf; this run has kind=none");
  EXPECT_EQ(refusal(configured({"algo=asace"}), "actor_code.inputs=3"),
            "--set: actor_code.inputs belongs to algo=cac, actor_code.kind=prefix; this run has "
            "algo=asace");
  EXPECT_EQ(refusal(AgentConfig{}, "critic.gamma=0.9"),
            "--set: critic.gamma: no longer a key: the critic's discount is exp(-dt/tau_c): set "
            "agent.tau_c [s]");
  EXPECT_EQ(refusal(AgentConfig{}, "critic.no_such=1").substr(0, 32),
            "--set: unknown key 'critic.no_su");
}

// The lists come from the registries: a name outside them is refused with every registered one.
TEST(AgentConfig, UnknownChoicesListTheRegisteredOnes) {
  EXPECT_EQ(refusal(AgentConfig{}, "algo=dqn"),
            "algo: unknown algorithm 'dqn' (expected " + algorithm_parts().choices() + ")");
  EXPECT_EQ(refusal(AgentConfig{}, "critic.kind=tabular"),
            "critic.kind: unknown critic 'tabular' (expected " + critic_parts().choices() + ")");
  EXPECT_EQ(refusal(AgentConfig{}, "critic_kind=tabular"),
            "critic_kind: unknown critic 'tabular' (expected " + critic_parts().choices() + ")");
  EXPECT_EQ(refusal(AgentConfig{}, "critic_step_rule=magic"),
            "critic_step_rule: unknown rule 'magic' (expected dt-scaled | fixed)");
  EXPECT_EQ(refusal(AgentConfig{}, "critic.activation=relu"),
            "critic.activation: activation: unknown name 'relu' (expected rational-tanh | tanh)");
  AgentConfig cfg;
  for (const std::string& algo : algorithm_parts().names()) {
    set_param(cfg, "algo", algo);
    EXPECT_EQ(cfg.algo_name(), algo);
    EXPECT_EQ(params_to_json(cfg)["algo"], algo);
  }
}

// 0.2.0's key names still read, as --set keys and in files.
TEST(AgentConfig, OldNamesAreAliases) {
  const AgentConfig cfg =
      configured({"critic_kind=linear", "critic_step_rule=fixed", "critic.output_step=0.25",
                  "actor_time_rule=continuous", "tau_a=2", "tau_n=0.1"});
  const nlohmann::json j = params_to_json(cfg);
  EXPECT_EQ(j["critic"]["kind"], "linear");
  EXPECT_EQ(j["critic"]["step_rule"], "fixed");
  EXPECT_EQ(j["critic"]["output_step"], 0.25);
  EXPECT_EQ(j["actor"]["time_rule"], "continuous");
  EXPECT_EQ(j["actor"]["tau_a"], 2.0);
  EXPECT_EQ(j["actor"]["tau_n"], 0.1);
  EXPECT_FALSE(j["critic"].contains("readout_step_ratio"));  // the fixed rule has none
}

// A file in 0.2.0's flat layout holds every key: the keys of what it did not choose had no
// effect, and are dropped; the rest read as the tree. A file in today's tree is read strictly.
TEST(AgentConfig, A020FileDropsTheKeysOfWhatItDidNotChoose) {
  const nlohmann::json old = nlohmann::json::parse(R"({
    "algo": "cac", "critic_kind": "linear", "tau_c": 0.7, "critic_step_rule": "dt-scaled",
    "critic_step_coef": 0.02, "critic_step_dt_ref": 0.01, "critic_readout_step_ratio": 1.0,
    "pg_baseline_rate": 0.001, "actor_time_rule": "per-step", "tau_a": 1.0, "tau_n": 0.0,
    "pg_baseline_rate_per_s": 0.1,
    "actor": {"hidden_units": 0, "noise_std": 0.2, "noise_correlation": 0.0, "trace_decay": 0.9,
              "learning_rate": 2.0, "bias_input": false, "bias_value": 1.0,
              "init_weight_range": 0.0, "activation": "tanh"},
    "actor_code": {"kind": "none", "centres": 7, "range": 2.0, "inputs": 0},
    "critic": {"hidden_units": 7, "gamma": 0.98, "hidden_step": 3e-6, "output_step": 1e-3,
               "ridge": 0.0, "hidden_init_range": 1.0, "bias_input": 1.0, "readout_bias": 1.0,
               "readout_init_first": 1.0, "activation": "tanh", "reward_units": true,
               "terminal_tail": true, "tail_gain_max": 0.0, "readout_gain_max": 0.0,
               "bootstrap_lambda": 1.0, "bootstrap_dt_ref": 0.02},
    "asace": {"alpha": 1000.0, "delta": 0.9, "noise_std": 0.01, "beta": 0.5, "lambda": 0.8,
              "gamma": 0.95}})");
  AgentConfig cfg;
  params_from_json(cfg, old);
  const nlohmann::json j = params_to_json(cfg);
  EXPECT_EQ(j["critic"]["kind"], "linear");
  EXPECT_EQ(j["critic"]["step_coef"], 0.02);
  EXPECT_EQ(j["critic"]["bias_input"], 1.0);
  EXPECT_EQ(j["critic"]["reward_units"], true);
  EXPECT_EQ(j["tau_c"], 0.7);
  EXPECT_EQ(j["actor"]["trace_decay"], 0.9);
  EXPECT_FALSE(j.contains("asace") || j["critic"].contains("hidden_units"));
  // Today's tree, read back, is the same configuration; a dead key in it is refused.
  AgentConfig back;
  params_from_json(back, j);
  EXPECT_EQ(params_to_json(back), j);
  nlohmann::json dead = j;
  dead["critic"]["hidden_units"] = 3;
  try {
    params_from_json(back, dead);
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()),
              "config: critic.hidden_units belongs to critic.kind=cascade; this run has "
              "kind=linear");
  }
}

TEST(AgentConfig, ValidationNamesTheKey) {
  for (const auto& [sets, key] : std::vector<std::pair<std::vector<const char*>, std::string>>{
           {{"tau_c=0"}, "tau_c"},
           {{"critic.step_dt_ref=-1"}, "critic.step_dt_ref"},
           {{"critic.readout_step_ratio=-1"}, "critic.readout_step_ratio"},
           {{"algo=pg", "pg_baseline_rate=2"}, "pg_baseline_rate"},
           {{"actor.trace_decay=1.5"}, "actor.trace_decay"},
           {{"actor.learning_rate=-1"}, "actor.learning_rate"},
           {{"critic.hidden_units=0"}, "critic.hidden_units"},
           {{"critic.hidden_units=20000"}, "critic.hidden_units"},
           {{"actor.time_rule=continuous", "actor.tau_a=0"}, "actor.tau_a"},
           {{"actor.time_rule=continuous", "actor.tau_n=-1"}, "actor.tau_n"},
           {{"algo=pg", "actor.time_rule=continuous", "pg_baseline_rate_per_s=-1"},
            "pg_baseline_rate_per_s"},
           {{"actor.noise_correlation=1"}, "actor.noise_correlation"},
           {{"critic.bootstrap_lambda=1.5"}, "critic.bootstrap_lambda"},
           {{"critic.bootstrap_dt_ref=0"}, "critic.bootstrap_dt_ref"},
           {{"algo=asace", "asace.delta=2"}, "asace.delta"}}) {
    AgentConfig c;
    std::vector<Setting> s;
    for (const char* a : sets) s.push_back(parse_assignment(a));
    apply_settings(c, std::move(s));
    try {
      c.validate("agent.");
      ADD_FAILURE() << key << " accepted";
    } catch (const UsageError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("agent." + key + ":", 0), 0U) << e.what();
    }
    EXPECT_THROW(make_agent(c, 0.01, 2, 1, 1), UsageError) << key;
  }
  const AgentConfig defaults;
  EXPECT_THROW(make_agent(defaults, 0.0, 2, 1, 1), UsageError);
  EXPECT_THROW(make_agent(defaults, 0.01, 0, 1, 1), UsageError);
}

TEST(Params, BadValuesNameTheKey) {
  const AgentConfig cfg;
  EXPECT_NE(refusal(cfg, "actor.noise_std=abc").find("actor.noise_std"), std::string::npos);
  EXPECT_NE(refusal(cfg, "critic.hidden_units=2.5").find("critic.hidden_units"), std::string::npos);
  EXPECT_NE(refusal(cfg, "actor.bias_input=maybe").find("actor.bias_input"), std::string::npos);
  EXPECT_NE(refusal(cfg, "tau_c").find("KEY=VALUE"), std::string::npos);
}

TEST(Params, JsonRoundTripOfEveryAlternative) {
  for (const auto& sets :
       std::vector<std::vector<const char*>>{{"actor.noise_std=0.125", "critic.ridge=0.01"},
                                             {"algo=pg", "actor.time_rule=continuous"},
                                             {"critic.kind=tdlambda"},
                                             {"critic.kind=none"},
                                             {"actor_code.kind=rbf-odd", "actor_code.centres=5"},
                                             {"algo=asace", "asace.alpha=10"}}) {
    AgentConfig cfg;
    std::vector<Setting> s;
    for (const char* a : sets) s.push_back(parse_assignment(a));
    apply_settings(cfg, std::move(s));
    const nlohmann::json j = params_to_json(cfg);
    AgentConfig back;
    params_from_json(back, nlohmann::json::parse(j.dump()));
    EXPECT_EQ(params_to_json(back), j) << sets.front();
  }
  AgentConfig cfg;
  EXPECT_THROW(params_from_json(cfg, nlohmann::json{{"actor", {{"typo", 1}}}}), UsageError);
  EXPECT_THROW(params_from_json(cfg, nlohmann::json{{"tau_c", "fast"}}), UsageError);
  EXPECT_THROW(params_from_json(cfg, nlohmann::json{{"critic", 3}}), UsageError);
}

TEST(Params, EveryKeyOfEveryAlternativeIsDocumented) {
  for (const std::string& algo : algorithm_parts().names()) {
    for (const std::string& critic : critic_parts().names()) {
      AgentConfig cfg;
      set_param(cfg, "algo", algo);
      if (algo == "cac") set_param(cfg, "critic.kind", critic);
      for (const auto& [key, doc] : param_keys(cfg)) EXPECT_FALSE(doc.empty()) << key;
    }
  }
}

// ---- The continuous-time parametrization (docs/learner.md §3.1) ----

TEST(AgentConfig, ContinuousRuleDerivesTheActorsPerStepConstants) {
  ActorParams p;
  EXPECT_EQ(p.time_rule, ActorTimeRule::PerStep);
  p.trace_decay = 0.9;
  p.noise_correlation = 0.3;
  EXPECT_EQ(params_to_json(effective_actor_params(p, 0.01)), params_to_json(p));
  p.time_rule = ActorTimeRule::Continuous;
  p.tau_a = 0.5;
  p.tau_n = 0.1;
  const ActorParams a = effective_actor_params(p, 0.02);
  EXPECT_EQ(a.time_rule, ActorTimeRule::PerStep);
  EXPECT_DOUBLE_EQ(a.trace_decay, std::exp(-0.04));
  EXPECT_DOUBLE_EQ(a.noise_correlation, std::exp(-0.2));
  EXPECT_EQ(a.learning_rate, p.learning_rate);  // per step at every dt (§3.1)
  EXPECT_EQ(a.noise_std, p.noise_std);          // the OU process's stationary std
  p.tau_n = 0.0;
  EXPECT_EQ(effective_actor_params(p, 0.02).noise_correlation, 0.0);  // white
  EXPECT_THROW(effective_actor_params(p, 0.0), UsageError);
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

// r_int = r under cac without a critic (in reward units, else r_int = (1 - gamma_c) r, a
// factor ~ dt/tau_c) and under pg without a baseline: the actor's rule alone.
AgentConfig continuous_actor(const char* algo, double tau_n) {
  AgentConfig cfg = configured({"actor.time_rule=continuous", "actor.tau_a=0.3",
                                "actor.noise_std=0.2", "actor.learning_rate=1"});
  set_param(cfg, "algo", algo);
  if (std::string(algo) == "cac") {
    cfg = configured(cfg, {"critic.kind=none", "critic.reward_units=true"});
  } else {
    set_param(cfg, "pg_baseline_rate_per_s", "0");
  }
  set_param(cfg, "actor.tau_n", std::to_string(tau_n));
  return cfg;
}

ActorParams& actor_of(AgentConfig& cfg) {
  return cfg.algo.holds<CacParams>() ? cfg.algo.as<CacParams>().actor.actor
                                     : cfg.algo.as<PgParams>().actor.actor;
}

// The expected actor weight change over one second of experience is the same at dt and dt/4
// under the continuous rule, for white and OU noise, with the reward itself (cac, no critic)
// and with the PG baseline; under the per-step rule (gamma_a fixed per step) it is not.
TEST(TimeInvariance_slow, ActorMeanWeightChangePerSecondDoesNotDependOnDt) {
  constexpr int kReplicates = 4000;
  for (const char* algo : {"cac", "pg"}) {
    for (const double tau_n : {0.0, 0.1}) {
      const AgentConfig cfg = continuous_actor(algo, tau_n);
      const std::string what = std::string(algo) + (tau_n > 0 ? ", OU noise" : ", white noise");
      expect_agree(mean_actor_change(cfg, kCoarseDt, kReplicates),
                   mean_actor_change(cfg, kCoarseDt / 4, kReplicates), what);
    }
  }
  AgentConfig per_step = continuous_actor("cac", 0.1);
  ActorParams& a = actor_of(per_step);
  a.time_rule = ActorTimeRule::PerStep;
  a.trace_decay = std::exp(-kCoarseDt / a.tau_a);
  a.noise_correlation = std::exp(-kCoarseDt / a.tau_n);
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
  const CacParams& cac = cfg.algo.as<CacParams>();
  Rng rng(7);  // the same initial critic at every dt and in every replicate
  CascadeCritic critic(cac.critic.as<CascadeCriticParams>(),
                       CriticSetup{1, std::exp(-dt / cac.tau_c), dt}, rng);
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

TEST(TimeInvariance_slow, CriticMeanWeightChangePerSecondDoesNotDependOnDt) {
  constexpr int kReplicates = 400;
  const AgentConfig cfg =
      configured({"critic.hidden_units=3", "critic.hidden_init_range=1", "critic.bias_input=1",
                  "critic.reward_units=true", "critic.activation=tanh"});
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

// Tests of the algorithm cac on its own: a critic's TD error as the actor's signal (terminal
// and truncated ends, dt-scaled step sizes, the discount from tau_c), its keys and aliases.
#include "cac/core/algos/cac.h"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../toy_task.h"
#include "cac/base/error.h"
#include "cac/base/params.h"
#include "cac/core/critics/registry.h"

namespace cac::core {
namespace {

const CacParams& cac_of(const AgentConfig& cfg) { return cfg.algo.as<CacParams>(); }

// r_int(t) = r(t) + gamma_c V(t) - V(t-1) with V(t) the critic's step value, 0 at t = 0;
// at a terminal V(T) = 0.
TEST(CriticSignal, TdErrorAtEveryStep) {
  const AgentConfig cfg = test::toy_agent_config();
  CriticSignal s(cac_of(cfg), 0.01, 2, 5);
  auto twin = s.critic().clone();
  s.begin_episode();
  double v_prev = 0.0;
  for (int t = 0; t < 10; ++t) {
    const double x[2] = {0.1 * t, -0.05 * t};
    const double r = t == 4 ? 0.5 : 0.0;
    const double r_int = s.step(x, r, t == 0);
    const double v = twin->step(x, r);
    EXPECT_EQ(s.value(), v);
    if (t > 0) {
      EXPECT_EQ(r_int, intrinsic_reward(s.gamma_c(), true, r, v, v_prev)) << t;
    }
    v_prev = v;
  }
  const double x[2] = {1.0, 1.0};
  EXPECT_DOUBLE_EQ(s.end_episode(x, -1.0, EpisodeEnd::Terminated, false), -1.0 - v_prev);
  EXPECT_EQ(s.value(), 0.0);
}

TEST(CriticSignal, TruncationBootstrapsOnTheLastObservation) {
  // A frozen critic: V(T) is exactly predict(x(T)).
  const AgentConfig cfg =
      test::configured(test::toy_agent_config(),
                       {"critic.step_rule=fixed", "critic.hidden_step=0", "critic.output_step=0"});
  CriticSignal s(cac_of(cfg), test::ToyTask::kDt, 2, 6);
  s.begin_episode();
  const double x[2] = {0.2, 0.1};
  s.step(x, 0.0, true);
  const double v_prev = s.value();
  const double xt[2] = {0.4, -0.3};
  const double v_expected = s.critic().predict(xt);
  const double r_int = s.end_episode(xt, 0.0, EpisodeEnd::Truncated, false);
  EXPECT_EQ(s.value(), v_expected);
  EXPECT_NE(s.value(), 0.0);
  EXPECT_DOUBLE_EQ(r_int, s.gamma_c() * s.value() - v_prev);
}

// gamma_c = exp(-dt/tau_c); the dt-scaled steps eps = coef (1 - gamma_c) dt/dt_ref for the
// hidden units and ratio * eps for the readout, for every trace critic.
TEST(CriticSignal, DtScaledCriticSteps) {
  for (const char* kind : {"critic.kind=cascade", "critic.kind=linear"}) {
    const AgentConfig cfg =
        test::configured(test::toy_agent_config(), {kind, "critic.readout_step_ratio=0.25"});
    for (double dt : {0.0025, 0.01, 0.02}) {
      CriticSignal s(cac_of(cfg), dt, 2, 1);
      const double gamma = std::exp(-dt / 0.5);
      EXPECT_DOUBLE_EQ(s.gamma_c(), gamma);
      const double eps = 1e-2 * (1 - gamma) * (dt / 0.01);
      const nlohmann::json c = s.critic().constants();
      if (c.contains("hidden_step")) {
        EXPECT_DOUBLE_EQ(c["hidden_step"].get<double>(), eps);
      }
      EXPECT_DOUBLE_EQ(c["output_step"].get<double>(), 0.25 * eps) << kind;
    }
  }
}

// critic.bootstrap_lambda is lambda per bootstrap_dt_ref seconds: per step lambda^(dt/dt_ref),
// so the bootstrap time constant tau_lambda = -dt/ln(lambda_step) is the same at every dt;
// lambda = 1 stays exactly 1 (no bootstrapping) and 0 stays 0.
TEST(CriticSignal, BootstrapLambdaIsReadPerReferencePeriod) {
  auto per_step = [](const AgentConfig& cfg, double dt) {
    return CriticSignal(cac_of(cfg), dt, 2, 1)
        .critic()
        .constants()["bootstrap_lambda"]
        .get<double>();
  };
  const AgentConfig none = test::toy_agent_config();
  for (double dt : {0.02, 0.01, 0.005, 0.0025}) EXPECT_EQ(per_step(none, dt), 1.0) << dt;
  const AgentConfig cfg = test::configured(none, {"critic.bootstrap_lambda=0.9"});
  const double tau_lambda = -0.02 / std::log(0.9);  // [s]
  for (double dt : {0.02, 0.01, 0.005, 0.0025}) {
    EXPECT_NEAR(-dt / std::log(per_step(cfg, dt)), tau_lambda, 1e-12 * tau_lambda) << dt;
  }
  EXPECT_DOUBLE_EQ(per_step(cfg, 0.02), 0.9);
  EXPECT_EQ(per_step(test::configured(none, {"critic.bootstrap_lambda=0"}), 0.005), 0.0);
}

// A discount that underflows at dt is named by the key that sets it.
TEST(CriticSignal, TheDiscountIsTauCs) {
  const AgentConfig cfg = test::configured({"tau_c=1e-9"});
  try {
    CriticSignal s(cac_of(cfg), 0.01, 2, 1);
    FAIL() << "tau_c 1e-9 accepted";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "tau_c: the discount exp(-dt/tau_c) = 0 is not in (0, 1)");
  }
}

// cac's keys: tau_c, the actor's, and the critic's under critic.*; 0.2.0's names still read.
TEST(CacParams, KeysAndOldNames) {
  AgentConfig cfg = test::configured(
      {"critic_kind=linear", "critic_step_coef=0.3", "critic_readout_step_ratio=0.5"});
  EXPECT_EQ(cac_of(cfg).critic.name(), "linear");
  const nlohmann::json j = params_to_json(cfg);
  EXPECT_EQ(j["critic"]["step_coef"], 0.3);
  EXPECT_EQ(j["critic"]["readout_step_ratio"], 0.5);
  EXPECT_FALSE(j["critic"].contains("hidden_units"));
  EXPECT_FALSE(j.contains("critic_kind"));
  // tau_a is the continuous rule's: refused under the per-step one, with the owner named.
  EXPECT_FALSE(j["actor"].contains("tau_a"));
  try {
    set_param(cfg, "tau_a", "2");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--set: tau_a belongs to actor.time_rule=continuous; this run has "
              "time_rule=per-step");
  }
  try {
    set_param(cfg, "critic.gamma", "0.5");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--set: critic.gamma: no longer a key: the critic's discount is exp(-dt/tau_c): "
              "set agent.tau_c [s]");
  }
}

}  // namespace
}  // namespace cac::core

// Named algorithm presets for the cart-pole: the tuned defaults of CAC and PG and the ablations
// of spec §5. Values and the reasons for them are in docs/tuning.md.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/error.h"
#include "base/excerpt.h"
#include "tasks/cartpole_trial.h"
#include "tasks/swingup_presets.h"
#include "tasks/task_presets.h"

namespace cac::tasks {

namespace {

// Tuned values (seeds 1-20, confirmed on 101-120; docs/tuning.md has the table).
// CAC: a longer actor trace and a larger actor step than the prototype's 0.95 / 1 halved the
// median epochs (seeds 1-20, dt 0.01: 21.5 -> 9.5) and shortened the thousand-epoch tail
// (p90 3516 -> 1150); the critic step stays at the prototype's 1e-2: 2e-2 produced stuck
// trials and 3e-2, though fastest, let the readout diverge in 5-10% of trials. PG: its own
// best step is 3 with the prototype's 0.95 trace.
constexpr double kCacActorStep = 2.0;
constexpr double kCacActorTraceDecay = 0.99;
constexpr double kPgActorStep = 3.0;
constexpr double kPgActorTraceDecay = 0.95;

// The actor shared by every preset (spec §5): one tanh output unit on the scaled
// (theta, theta_dot), starting at zero weights, noise s = 0.05 (a_max s = 0.5 m/s^2 keeps the
// unobserved cart drift small), no bias input (the prototype found the bias input decisive:
// with it both algorithms need thousands of epochs).
void cartpole_actor(core::AgentConfig& a, double step, double trace_decay) {
  a.actor.hidden_units = 0;
  a.actor.noise_std = 0.05;
  a.actor.trace_decay = trace_decay;
  a.actor.learning_rate = step;
  a.actor.bias_input = false;
  a.actor.bias_value = 1.0;
  a.actor.init_weight_range = 0.0;
  a.actor.activation = core::Activation::Tanh;
}

// Cart-pole critic defaults (spec §5): H = 7, hidden init U(+-1), bias input 1, readout 1 on
// h_1, target in reward units, terminal tail. gamma and the step sizes are derived per dt by
// the agent (see core::effective_critic_params).
core::CascadeCriticParams cartpole_critic_defaults() {
  core::CascadeCriticParams p;
  p.hidden_units = 7;
  p.hidden_init_range = 1.0;
  p.bias_input = 1.0;
  p.readout_init_first = 1.0;
  p.reward_units = true;
  p.terminal_tail = true;
  // gamma, hidden_step and output_step are derived per dt (effective_critic_params); the
  // values below are only used under critic_step_rule = fixed.
  p.hidden_step = 1e-4;
  p.output_step = 1e-4;
  return p;
}

// The cascade critic of spec §5: H = 7, hidden init U(+-1), bias input 1, readout 1 on h_1,
// value in reward units (else r_int is (1-gamma_c) times too small for the actor's step),
// terminal tail, tau_c = 0.5 s; step sizes 1e-2 (1-gamma_c) (dt/0.01) for hidden and output.
void cartpole_critic(core::AgentConfig& a) {
  a.critic_kind = core::CriticKind::Cascade;
  a.tau_c = 0.5;
  a.critic_step_rule = core::CriticStepRule::DtScaled;
  a.critic_step_coef = 1e-2;
  a.critic_step_dt_ref = 0.01;
  a.critic = cartpole_critic_defaults();
  a.critic.hidden_units = 7;
  a.critic.activation = core::Activation::Tanh;
}

TrainConfig cac_config() {
  TrainConfig c;
  c.agent.algo = core::Algo::Cac;
  cartpole_critic(c.agent);
  cartpole_actor(c.agent, kCacActorStep, kCacActorTraceDecay);
  return c;
}

TrainConfig pg_config() {
  TrainConfig c;
  c.agent.algo = core::Algo::Pg;
  c.agent.critic_kind = core::CriticKind::None;
  c.agent.pg_baseline_rate = 1e-3;              // EWMA baseline; 0 and 1e-2 were no better
  c.agent.critic = cartpole_critic_defaults();  // unused by pg; the cart-pole's, as in cac
  cartpole_actor(c.agent, kPgActorStep, kPgActorTraceDecay);
  return c;
}

// The continuous-time presets (issue 11): the same actor and critic with constants in seconds
// (core::ActorTimeRule::Continuous), so that they mean the same thing at every dt. Each was
// tuned at dt 0.01 with the same budget (72 + 6 settings, 20 trials each, seed 11, capped at
// 2000 epochs; docs/tuning.md, "-ct presets") and frozen; OU exploration won for all three.
struct CtActor {
  double step;       // epsilon_a [1], the same at every dt (docs/learner.md 3.1)
  double noise_std;  // stationary std of the OU noise [action units]
  double noise_tau;  // tau_n [s]
  double trace_tau;  // tau_a [s]
};
constexpr CtActor kCacCtActor{4.0, 0.1, 0.1, 1.0};
constexpr CtActor kPgCtActor{1.0, 0.2, 0.3, 1.0};
constexpr CtActor kNoCriticCtActor{2.0, 0.1, 0.1, 0.3};
constexpr double kPgCtBaselineRatePerS = 0.1;  // [1/s] beta = 1e-3 at dt 0.01, as pg (untuned)

void continuous_actor(core::AgentConfig& a, const CtActor& ct) {
  a.actor_time_rule = core::ActorTimeRule::Continuous;
  a.actor.learning_rate = ct.step;
  a.actor.noise_std = ct.noise_std;
  a.tau_n = ct.noise_tau;
  a.tau_a = ct.trace_tau;
}

TrainConfig cac_ct_config(const CtActor& ct) {
  TrainConfig c = cac_config();
  continuous_actor(c.agent, ct);
  return c;
}

TrainConfig pg_ct_config(const CtActor& ct) {
  TrainConfig c = pg_config();
  continuous_actor(c.agent, ct);
  c.agent.pg_baseline_rate_per_s = kPgCtBaselineRatePerS;
  return c;
}

// The local-code presets (issue 11, the slow mode): a -ct preset whose actor reads the odd
// Gaussian code of the observation (core/actor_code.h, docs/learner.md 3.2) instead of the
// observation; the critic reads the observation as before. Each was screened with the same 20
// settings (40 trials, seed 11, dt 0.01, cap 2000; docs/tuning.md, "The local-code presets").
struct RbfActor {
  CtActor ct;
  int centres;   // Gaussian centres per observation dimension [count]
  double range;  // outer centres [observation units]
};
constexpr RbfActor kCacRbfActor{{8.0, 0.2, 0.1, 1.0}, 9, 2.0};
constexpr RbfActor kPgRbfActor{{8.0, 0.2, 0.3, 1.0}, 9, 2.0};
constexpr RbfActor kNoCriticRbfActor{{8.0, 0.2, 0.1, 0.9}, 9, 2.0};

TrainConfig with_rbf_actor(TrainConfig c, const RbfActor& r) {
  continuous_actor(c.agent, r.ct);
  c.agent.actor_code.kind = core::ActorCodeKind::RbfOdd;
  c.agent.actor_code.centres = r.centres;
  c.agent.actor_code.range = r.range;
  return c;
}

TrainConfig with_critic(TrainConfig c, core::CriticKind kind) {
  c.agent.critic_kind = kind;
  return c;
}

// The long-horizon presets (issue 11, E2): the four -ct learners retuned on `--task long` with
// one equal budget (docs/tuning.md, "The long-horizon presets"), the task's rules applied as by
// --task long. tau_c is the critic's horizon [s] (the -ct presets': 0.5 s).
struct CtLong {
  CtActor actor;
  double critic_tau;  // tau_c [s]
};
// Frozen from 24 settings x 20 trials each (dt 0.01, seed 32, cap 3000). A longer critic
// horizon (tau_c 2 or 5 s) solved at most 9 of 20 with either critic; tau_c stays 0.5 s.
constexpr double kCtCriticTau = 0.5;  // [s]
constexpr CtLong kCacCtLong{{1.0, 0.1, 0.1, 1.0}, kCtCriticTau};
constexpr CtLong kLinearCtLong{{0.25, 0.1, 0.1, 0.3}, kCtCriticTau};
constexpr CtLong kNoCriticCtLong{{0.25, 0.2, 0.1, 0.3}, kCtCriticTau};
constexpr CtLong kPgCtLong{{0.5, 0.2, 0.3, 3.0}, kCtCriticTau};

TrainConfig on_long_task(TrainConfig c, const CtLong& l) {
  continuous_actor(c.agent, l.actor);
  c.agent.tau_c = l.critic_tau;
  long_horizon_task(c.task);
  return c;
}

// The long-horizon preset `name`, if it is one.
std::optional<TrainConfig> long_preset(std::string_view name) {
  if (name == "cac-ct-long") return on_long_task(cac_config(), kCacCtLong);
  if (name == "cac-linear-ct-long") {
    return on_long_task(with_critic(cac_config(), core::CriticKind::Linear), kLinearCtLong);
  }
  if (name == "cac-nocritic-ct-long") {
    return on_long_task(with_critic(cac_config(), core::CriticKind::None), kNoCriticCtLong);
  }
  if (name == "pg-ct-long") return on_long_task(pg_ct_config(kPgCtLong.actor), kPgCtLong);
  return std::nullopt;
}

// Barto, Sutton & Anderson (1983): their ASE/ACE parameters (core::AseAceParams defaults) on
// the 162 boxes of the cart-pole (tasks/cartpole_boxes.h).
TrainConfig asace_config() {
  TrainConfig c;
  c.agent.algo = core::Algo::Asace;
  c.agent.critic_kind = core::CriticKind::None;  // the ACE is its critic; the cascade is unused
  c.agent.critic = cartpole_critic_defaults();
  c.task.observation = Observation::Boxes;
  return c;
}

}  // namespace

std::vector<std::string> preset_names() {
  std::vector<std::string> names{"cac",
                                 "pg",
                                 "cac-nocritic",
                                 "cac-linear",
                                 "cac-bias",
                                 "pg-bias",
                                 "asace",
                                 "cac-ct",
                                 "pg-ct",
                                 "cac-nocritic-ct",
                                 "cac-linear-ct",
                                 "cac-rbf-ct",
                                 "pg-rbf-ct",
                                 "cac-nocritic-rbf-ct",
                                 "cac-ct-long",
                                 "cac-linear-ct-long",
                                 "cac-nocritic-ct-long",
                                 "pg-ct-long"};
  for (auto& n : swingup_preset_names()) names.push_back(std::move(n));
  return names;
}

TrainConfig preset(std::string_view algo) {
  if (algo == "cac") return cac_config();
  if (algo == "pg") return pg_config();
  if (algo == "cac-nocritic") {
    TrainConfig c = cac_config();
    c.agent.critic_kind = core::CriticKind::None;
    return c;
  }
  if (algo == "cac-linear") {
    TrainConfig c = cac_config();
    c.agent.critic_kind = core::CriticKind::Linear;
    return c;
  }
  if (algo == "cac-bias") {
    TrainConfig c = cac_config();
    c.agent.actor.bias_input = true;
    return c;
  }
  if (algo == "pg-bias") {
    TrainConfig c = pg_config();
    c.agent.actor.bias_input = true;
    return c;
  }
  if (algo == "asace") return asace_config();
  if (algo == "cac-ct") return cac_ct_config(kCacCtActor);
  if (algo == "pg-ct") return pg_ct_config(kPgCtActor);
  if (algo == "cac-nocritic-ct") {
    TrainConfig c = cac_ct_config(kNoCriticCtActor);  // tuned on its own, like pg-ct
    c.agent.critic_kind = core::CriticKind::None;
    return c;
  }
  if (algo == "cac-linear-ct") {
    TrainConfig c = cac_ct_config(kCacCtActor);  // the ablation of cac-ct's critic
    c.agent.critic_kind = core::CriticKind::Linear;
    return c;
  }
  if (algo == "cac-rbf-ct") return with_rbf_actor(cac_config(), kCacRbfActor);
  if (algo == "pg-rbf-ct") return with_rbf_actor(pg_ct_config(kPgRbfActor.ct), kPgRbfActor);
  if (algo == "cac-nocritic-rbf-ct") {
    TrainConfig c = with_rbf_actor(cac_config(), kNoCriticRbfActor);
    c.agent.critic_kind = core::CriticKind::None;
    return c;
  }
  if (auto c = long_preset(algo)) return *c;
  if (const std::string_view base = swingup_base_preset(algo); !base.empty()) {
    TrainConfig c = preset(base);  // the swing-up presets: task and learner of docs/swingup.md
    apply_swingup_preset(algo, c);
    return c;
  }
  std::string names;
  for (const auto& n : preset_names()) names += (names.empty() ? "" : " | ") + n;
  throw UsageError("--algo: unknown algorithm '" + excerpt(algo) + "' (" + names + ")");
}

}  // namespace cac::tasks

// The swing-up task preset and its four learners. Values and reasons: docs/swingup.md.
#include "tasks/swingup_presets.h"

#include <array>

namespace cac::tasks {

namespace {

// The task (issue 16): start hanging with small offsets, a fixed +-2.4 m track whose ends
// terminate the episode with a penalty, 20 s episodes (a time-out bootstraps on V), success
// when upright over the last 10 s, three such episodes in a row.
constexpr double kHangingDeg = 180.0;   // [deg]
constexpr double kInitThetaDeg = 5.0;   // [deg] start offset from hanging
constexpr double kInitX = 0.1;          // [m]
constexpr double kInitVelocity = 0.01;  // [m/s], [rad/s]
constexpr double kTrack = 2.4;          // [m]
constexpr double kEpisodeS = 20.0;      // [s]
constexpr double kHoldS = 10.0;         // [s]
constexpr double kHoldThetaDeg = 12.0;  // [deg]
constexpr double kXDotScale = 3.0;      // [m/s] trig observation scale
constexpr double kThetaDotScale = 8.0;  // [rad/s] trig observation scale
// Hitting a track end: worse than hanging for the rest of time, whose discounted value is
// -tau_c (reward cos(theta) dt, V in reward units) for every tau_c below 2 s.
constexpr double kTrackPenalty = -2.0;

// The learners (tuned: docs/swingup.md).
constexpr double kTauC = 1.0;            // [s] critic time constant (Doya 2000: 1 s)
constexpr double kActorNoise = 0.3;      // action units: a_max s = 1.5 m/s^2
constexpr double kTauA = 1.0;            // [s] actor trace time constant, = tau_c
constexpr double kTauN = 0.1;            // [s] OU exploration time constant
constexpr double kPgBaselineRate = 0.1;  // [1/s] PG baseline EWMA rate
// Actor steps, each algorithm's best of the same grid (docs/swingup.md): 1, 3, 10, 30, 100
// at tau_n 0.3 s, then the best two at tau_n 0.1 s (2 seeds, 600-1000 episodes each).
// One value per learner: cac (cascade critic), cac-linear, cac-nocritic, pg.
struct PerLearner {
  double cac, linear, nocritic, pg;
};
constexpr PerLearner kGridSteps{10.0, 30.0, 10.0, 30.0};
// The -gated presets (the grid code plus the upright linear features): each learner's best of
// one equal grid, actor step 1, 3, 10, 30 x gate power 16, 4 (2 seeds, 1000 episodes each;
// docs/swingup.md, docs/data/swingup/tune2.log). The rule: most won trials, then most
// successful episodes, then the highest mean cos(theta) over the last 50 episodes.
constexpr PerLearner kGatedSteps{3.0, 10.0, 3.0, 3.0};
constexpr PerLearner kGatePower{16.0, 16.0, 4.0, 4.0};
constexpr double kCriticStepCoef = 0.3;  // dt-scaled rule coefficient
// The cascade's readout sees its hidden units' outputs, of order 1 in every state: at the
// hidden units' step its in-flight gain eps/(1-gamma) |h|^2 over a 1/(1-gamma)-step trace ran
// away (V of +-2000 within 100 episodes); 1/100 of it learns V(hanging) = -1.0 (the exact -tau_c).
constexpr double kCascadeReadoutRatio = 0.01;
constexpr int kCascadeUnits = 3;

struct SwingupPreset {
  std::string_view name;
  std::string_view base;  // the algorithm preset it starts from
  bool gated;             // the grid code plus the upright linear features
};
constexpr std::array kPresets{SwingupPreset{"cac-swingup", "cac", false},
                              SwingupPreset{"cac-linear-swingup", "cac-linear", false},
                              SwingupPreset{"cac-nocritic-swingup", "cac-nocritic", false},
                              SwingupPreset{"pg-swingup", "pg", false},
                              SwingupPreset{"cac-swingup-gated", "cac", true},
                              SwingupPreset{"cac-linear-swingup-gated", "cac-linear", true},
                              SwingupPreset{"cac-nocritic-swingup-gated", "cac-nocritic", true},
                              SwingupPreset{"pg-swingup-gated", "pg", true}};

const SwingupPreset* find_preset(std::string_view name) {
  for (const auto& p : kPresets) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

void swingup_actor(core::ActorParams& a, double step) {
  a.hidden_units = 0;  // the Gaussian grid makes the one output unit's policy nonlinear
  a.noise_std = kActorNoise;
  a.learning_rate = step;
  a.bias_input = false;  // the grid code sums to 1: a bias is already in its span
  a.init_weight_range = 0.0;
  a.activation = core::Activation::Tanh;
}

double for_learner(const core::AgentConfig& a, const PerLearner& values) {
  if (a.algo == core::Algo::Pg) return values.pg;
  if (a.critic_kind == core::CriticKind::Linear) return values.linear;
  if (a.critic_kind == core::CriticKind::None) return values.nocritic;
  return values.cac;
}

}  // namespace

void swingup_task(CartPoleTaskParams& t) {
  t.actuation = sim::Actuation::Acceleration;
  t.a_max = kSwingupAccel;
  t.init_theta_mean_deg = kHangingDeg;
  t.init_theta_deg = kInitThetaDeg;
  t.init_x = kInitX;
  t.init_x_dot = kInitVelocity;
  t.init_theta_dot = kInitVelocity;
  t.free_joint = true;
  t.track = Track::Absolute;
  t.fail_x = kTrack;
  t.reward = RewardKind::CosTheta;
  t.reward_fail = kTrackPenalty;
  t.success_s = kEpisodeS;
  t.success_steps = 0;
  t.hold_s = kHoldS;
  t.hold_theta_deg = kHoldThetaDeg;
  t.successes_to_win = kSuccessesToWin;
  t.max_failures = 0;
  t.observation = Observation::Rbf;
  t.observe_cart = true;
  t.x_dot_scale = kXDotScale;
  t.theta_dot_scale = kThetaDotScale;
  t.obs_noise_std = 0.0;
}

void apply_swingup(TrainConfig& cfg) {
  swingup_task(cfg.task);
  core::AgentConfig& a = cfg.agent;
  // The gated presets keep their steps when --task swingup applies this again.
  swingup_actor(a.actor, for_learner(a, cfg.task.rbf.upright_linear ? kGatedSteps : kGridSteps));
  // Time constants in seconds (docs/learner.md 3.1): OU exploration, the exploration of a swing
  // needs pushes held for a good part of the 1.6 s period; white noise at 100 Hz averages out
  // (with it the pole never left the bottom: mean cos(theta) -0.99 over 300 episodes).
  a.actor_time_rule = core::ActorTimeRule::Continuous;
  a.tau_a = kTauA;
  a.tau_n = kTauN;
  a.pg_baseline_rate_per_s = kPgBaselineRate;
  a.tau_c = kTauC;
  a.critic_step_rule = core::CriticStepRule::DtScaled;
  a.critic_step_coef = kCriticStepCoef;
  a.critic_readout_step_ratio =
      a.critic_kind == core::CriticKind::Cascade ? kCascadeReadoutRatio : 1.0;
  a.critic.hidden_units = kCascadeUnits;
  // No constant inputs: the grid code sums to 1, so a constant is already in its span, and a
  // bias input of 1 would carry a per-step gain eps/(1-gamma) of order 1 over a trace 1/(1-gamma)
  // steps long, which made the value run away (docs/swingup.md).
  a.critic.bias_input = 0.0;
  a.critic.readout_bias = 0.0;
}

void apply_swingup_gated(TrainConfig& cfg) {
  cfg.task.rbf.upright_linear = true;
  cfg.task.rbf.gate_power = for_learner(cfg.agent, kGatePower);
  apply_swingup(cfg);
}

std::string_view swingup_base_preset(std::string_view name) {
  const SwingupPreset* p = find_preset(name);
  return p ? p->base : std::string_view{};
}

void apply_swingup_preset(std::string_view name, TrainConfig& cfg) {
  const SwingupPreset* p = find_preset(name);
  if (p && p->gated) {
    apply_swingup_gated(cfg);
  } else {
    apply_swingup(cfg);
  }
}

std::vector<std::string> swingup_preset_names() {
  std::vector<std::string> names;
  names.reserve(kPresets.size());
  for (const auto& p : kPresets) names.emplace_back(p.name);
  return names;
}

}  // namespace cac::tasks

// The cart-pole swing-up (`--task swingup`): the task's rules and the tuned swing-up learners
// (`cac-swingup`, `cac-linear-swingup`, `cac-nocritic-swingup`, `pg-swingup`, and each with
// `-gated` upright linear features). docs/swingup.md has the rules, the reasons and the tuning.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "tasks/cartpole_trial.h"

namespace cac::tasks {

// The largest cart acceleration [m/s^2]. Below g a constant full push from hanging at rest
// cannot lift the pole: in the cart's frame the pole is a pendulum under the tilted gravity
// (-a, -g), released at rest atan(a/g) from that field's bottom, so it swings at most
// 2 atan(a/g) from hanging (54 deg at 5 m/s^2); the energy must be pumped over swings.
inline constexpr double kSwingupAccel = 5.0;

// The swing-up rules (docs/swingup.md): hanging start, free joint, absolute +-2.4 m track with
// a penalty, cos(theta) dt reward, 20 s episodes, upright (12 deg) over the last 10 s.
void swingup_task(CartPoleTaskParams& t);

// The swing-up rules and the tuned learner for cfg's algorithm (cac with a cascade, linear or
// no critic, or pg), all on the Gaussian grid code of the state; with task.rbf.upright_linear
// already on, the actor steps tuned for the gated code. Idempotent.
void apply_swingup(TrainConfig& cfg);

// The upright linear features on the grid code (task.rbf.upright_linear) with each learner's
// tuned gate power, then apply_swingup, which takes the actor steps tuned for them: the
// `-gated` presets.
void apply_swingup_gated(TrainConfig& cfg);

// "cac-swingup", ...: the base preset's name, or empty if `name` is not a swing-up preset.
std::string_view swingup_base_preset(std::string_view name);
// The swing-up preset `name`'s task and learner on cfg (its base preset): apply_swingup, or
// apply_swingup_gated for the `-gated` presets.
void apply_swingup_preset(std::string_view name, TrainConfig& cfg);
std::vector<std::string> swingup_preset_names();

}  // namespace cac::tasks

// Sizes the learners accept, checked where their parameters are validated.
#pragma once

namespace cac::core {

// Hidden units of the actor and of the cascade critic: their weights are H x (inputs + H), so a
// larger count exhausts memory before it learns anything.
inline constexpr int kMaxHiddenUnits = 10000;

}  // namespace cac::core

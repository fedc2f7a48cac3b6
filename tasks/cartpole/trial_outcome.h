// How a trial ends, one name table for the trial protocol, trials.csv and the sweep: success
// (kSuccessesToWin consecutive successful epochs), stuck (max_epochs without that), or
// diverged (the learner or the physics stopped being finite; a failure too).
#pragma once

#include <array>
#include <string_view>

#include "cac/base/enum_names.h"

namespace cac::tasks {

enum class TrialOutcome { Success, Stuck, Diverged };

constexpr auto enum_names(TrialOutcome) {
  return std::array{EnumName{TrialOutcome::Success, "success"},
                    EnumName{TrialOutcome::Stuck, "stuck"},
                    EnumName{TrialOutcome::Diverged, "diverged"}};
}
constexpr std::string_view enum_noun(TrialOutcome) { return "outcome"; }

}  // namespace cac::tasks

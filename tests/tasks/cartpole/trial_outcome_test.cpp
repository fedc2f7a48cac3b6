// Tests of tasks/cartpole/trial_outcome.h: the outcome names written to trials.csv.
#include "cac/tasks/cartpole/trial_outcome.h"

#include <gtest/gtest.h>

#include "cac/base/error.h"

namespace cac::tasks {
namespace {

TEST(TrialOutcome, NamesAreTheFileSpellings) {
  EXPECT_EQ(enum_name(TrialOutcome::Success), "success");
  EXPECT_EQ(enum_name(TrialOutcome::Stuck), "stuck");
  EXPECT_EQ(enum_name(TrialOutcome::Diverged), "diverged");
  for (const auto& n : enum_names(TrialOutcome{})) {
    EXPECT_EQ(parse_enum<TrialOutcome>("outcome", n.name), n.value);
  }
  EXPECT_THROW(parse_enum<TrialOutcome>("outcome", "fail"), UsageError);
}

}  // namespace
}  // namespace cac::tasks

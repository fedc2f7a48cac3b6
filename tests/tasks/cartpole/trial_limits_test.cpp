// Tests of tasks/cartpole/trial_limits.h: each limit is refused with a message naming the flag or
// key and the limit, and the paper presets at every paper dt pass.
#include "cac/tasks/cartpole/trial_limits.h"
#include "cac/tasks/presets/run_resolver.h"

#include <string>

#include <gtest/gtest.h>

#include "cac/base/error.h"
#include "cac/base/params.h"

namespace cac::tasks {
namespace {

std::string refusal(const TrainConfig& cfg, double dt) {
  try {
    check_trial(cfg, dt, "--dt");
  } catch (const UsageError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(TrialLimits, PaperPresetsPassAtEveryPaperDt) {
  for (const auto& name : preset_names()) {
    for (const double dt : {0.04, 0.02, 0.01, 0.005, 0.0025}) {
      EXPECT_EQ(refusal(preset(name), dt), "accepted") << name << " dt " << dt;
    }
  }
}

TEST(TrialLimits, DtOutsideItsRangeNamesTheFlagAndTheRange) {
  const TrainConfig cfg = preset("cac");
  EXPECT_EQ(refusal(cfg, 1e308), "--dt: must be in [1e-05, 1] s, got 1e+308");
  EXPECT_EQ(refusal(cfg, 1e-9), "--dt: must be in [1e-05, 1] s, got 1e-09");
  EXPECT_EQ(refusal(cfg, kMinDt), "accepted");
  EXPECT_EQ(refusal(cfg, kMaxDt), "accepted");
  EXPECT_THROW(check_dt(0.0, "--dts"), UsageError);
  EXPECT_THROW(check_dt(-0.01, "--dts"), UsageError);
}

TEST(TrialLimits, AbsurdSizesNameTheKeyAndTheLimit) {
  TrainConfig cfg = preset("cac");
  cfg.task.substeps = 1'000'000'000;
  EXPECT_EQ(refusal(cfg, 0.01), "task.substeps: 1000000000 exceeds the limit of 1000");
  cfg = preset("cac");
  cfg.task.success_s = 1e6;
  EXPECT_NE(refusal(cfg, 0.01).find("exceeds the limit of 10000000 steps"), std::string::npos);
  cfg = preset("cac");
  set_param(cfg, "agent.critic.hidden_units", "1000000");
  EXPECT_EQ(refusal(cfg, 0.01),
            "agent.critic.hidden_units: 1000000 exceeds the limit of 10000 units");
  cfg = preset("cac");
  set_param(cfg, "agent.actor.hidden_units", "20000");
  EXPECT_EQ(refusal(cfg, 0.01), "agent.actor.hidden_units: 20000 exceeds the limit of 10000 units");
}

TEST(TrialLimits, DerivedParametersAreCheckedWithTheirKey) {
  TrainConfig cfg = preset("cac");
  set_param(cfg, "agent.tau_c", "1e-9");  // exp(-dt / tau_c) underflows to a discount of 0
  const std::string why = refusal(cfg, 0.01);
  EXPECT_EQ(why.rfind("agent.tau_c: the discount exp(-dt/tau_c) = 0 is not in (0, 1)", 0), 0U)
      << why;
  EXPECT_NE(why.find("derived from dt 0.01 s"), std::string::npos) << why;
}

}  // namespace
}  // namespace cac::tasks

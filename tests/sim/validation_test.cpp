// Tests of sim/validation.cpp: every physical validation case is within its tolerance, and the
// report formats are well formed.
#include "cac/sim/validation.h"

#include <set>
#include <string>

#include <gtest/gtest.h>

namespace cac::sim {
namespace {

// run_validation() takes ~0.5 s and each TEST runs in its own process under ctest, so the
// physics is checked in one test and the report formats on synthetic rows.
TEST(Validation, EveryCaseWithinTolerance) {
  const std::vector<ValidationRow> rows = run_validation();
  std::set<std::string> names;
  for (const ValidationRow& r : rows) {
    names.insert(r.case_name);
    EXPECT_TRUE(r.pass) << r.case_name << " / " << r.quantity << ": error " << r.error
                        << " > tolerance " << r.tolerance;
    if (r.quantity.find("slope") != std::string::npos) {
      EXPECT_GT(r.value, 0.8);
      EXPECT_LT(r.value, 1.2);
    }
  }
  EXPECT_TRUE(all_pass(rows));
  for (const char* expected :
       {"bullet_vs_semi_implicit", "bullet_first_order", "bullet_rk4", "energy_semi_implicit",
        "energy_rk4", "momentum_semi_implicit", "momentum_rk4", "acceleration_inverse_dynamics",
        "acceleration_joint_motor", "hanging_period"}) {
    EXPECT_EQ(names.count(expected), 1U) << expected;
  }
}

std::vector<ValidationRow> synthetic_rows() {
  return {{"a", "x, with a comma", 1.0, 1.0, 2.0, true},
          {"b", "y \"quoted\"", 3.0, 3.0, 2.0, false}};
}

TEST(Validation, CsvHasHeaderAndOneLinePerRow) {
  const std::string csv = validation_csv(synthetic_rows());
  EXPECT_EQ(csv,
            "case,quantity,value,error,tolerance,ok\n"
            "a,\"x, with a comma\",1,1,2,1\n"
            "b,\"y \"\"quoted\"\"\",3,3,2,0\n");
}

TEST(Validation, AllPassAndTableReflectFailures) {
  std::vector<ValidationRow> r = synthetic_rows();
  EXPECT_FALSE(all_pass(r));
  EXPECT_NE(validation_table(r).find("FAIL"), std::string::npos);
  r.pop_back();
  EXPECT_TRUE(all_pass(r));
  EXPECT_EQ(validation_table(r).find("FAIL"), std::string::npos);
}

}  // namespace
}  // namespace cac::sim

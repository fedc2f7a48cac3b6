// Physics validation of the Bullet cart-pole: each case measures one physical property against
// the exact equations or an invariant. Shared by the GoogleTests and `cac validate`.
#pragma once

#include <string>
#include <vector>

namespace cac::sim {

struct ValidationRow {
  std::string case_name;  // e.g. "bullet_vs_semi_implicit"
  std::string quantity;   // what was measured, with its unit
  double value = 0.0;     // the measured value (e.g. an error, a slope, a period)
  double error = 0.0;     // the part compared with the tolerance (|value - expected|)
  double tolerance = 0.0;
  bool pass = false;  // error <= tolerance (and finite)
};

// Runs every case (well under a second in a Release build).
std::vector<ValidationRow> run_validation();

bool all_pass(const std::vector<ValidationRow>& rows);
// CSV with header case,quantity,value,error,tolerance,ok; numbers in full precision.
std::string validation_csv(const std::vector<ValidationRow>& rows);
// Aligned human-readable table, one row per line.
std::string validation_table(const std::vector<ValidationRow>& rows);

}  // namespace cac::sim

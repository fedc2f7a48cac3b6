// Microstimulus features of one stimulus (Ludvig, Sutton & Kehoe 2008).
#include "cac/tasks/cues/cue_code.h"

#include <cmath>
#include <string>

#include "cac/base/error.h"
#include "cac/base/number.h"

namespace cac::tasks {

void MicrostimulusCode::validate(std::string_view prefix) const {
  auto fail = [&](const std::string& what) { throw UsageError(std::string(prefix) + what); };
  if (count < 1) fail("count: must be >= 1, got " + std::to_string(count));
  if (!(width > 0.0 && std::isfinite(width)))
    fail("width: must be > 0, got " + format_double(width));
  if (!(decay > 0.0 && decay < 1.0)) fail("decay: must be in (0, 1), got " + format_double(decay));
}

void MicrostimulusCode::features(int age, std::span<double> out) const {
  if (static_cast<int>(out.size()) != count)
    throw RuntimeFailure("MicrostimulusCode: output size does not match count");
  if (age < 0) {
    for (double& x : out) x = 0.0;
    return;
  }
  const double y = std::pow(decay, age);
  const double inv_two_var = 1.0 / (2.0 * width * width);
  for (int i = 1; i <= count; ++i) {
    const double d = y - static_cast<double>(i) / count;
    out[static_cast<std::size_t>(i - 1)] = y * std::exp(-d * d * inv_two_var);
  }
}

}  // namespace cac::tasks

// Input codes of the two-cue task: what the critic sees of the stimulus stream. The paper's
// decaying channels, a complete serial compound (tapped delay line), or microstimuli
// (Ludvig, Sutton & Kehoe 2008); the last two give the critic a representation of elapsed time.
#pragma once

#include <array>
#include <span>
#include <string_view>

#include "cac/base/enum_names.h"

namespace cac::tasks {

enum class InputCode : int { Paper = 0, Csc = 1, Microstimulus = 2 };
constexpr auto enum_names(InputCode) {
  return std::array{EnumName{InputCode::Paper, "paper"}, EnumName{InputCode::Csc, "csc"},
                    EnumName{InputCode::Microstimulus, "microstimulus"}};
}
constexpr std::string_view enum_noun(InputCode) { return "input code"; }

// Microstimuli of one stimulus: a memory trace y = 1 at onset, y <- decay*y each step after,
// read by `count` Gaussian basis functions of the trace height,
//   x_i = y * exp(-(y - i/count)^2 / (2 width^2)),  i = 1..count.
// Feature i peaks near y = i/count, i.e. at age log(i/count)/log(decay) steps: later microstimuli
// peak later and, spanning equal steps of y, cover ever more steps (temporal precision falls
// with elapsed time). Defaults: Ludvig, Sutton & Kehoe (2008), see docs/results.md §3.
struct MicrostimulusCode {
  int count = 50;        // m, microstimuli per stimulus
  double width = 0.08;   // sigma, basis width in trace height [1]
  double decay = 0.985;  // trace retention per step [1/step]

  // Throws UsageError naming the first bad field as prefix + name.
  void validate(std::string_view prefix) const;
  // x_1..x_count for a stimulus whose onset was `age` steps ago (age < 0: never, all zero).
  void features(int age, std::span<double> out) const;

  template <class V>
  void visit(V& v) {
    v("count", count, "microstimuli per cue, m [1]");
    v("width", width, "width sigma of the microstimuli, in trace height [1]");
    v("decay", decay, "retention of the microstimulus memory trace per step, in (0, 1) [1/step]");
  }
};

}  // namespace cac::tasks

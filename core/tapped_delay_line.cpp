// The tapped delay line: one active binary feature per line, moving one tap per step.
#include "cac/core/tapped_delay_line.h"

#include <string>

#include "cac/base/error.h"

namespace cac::core {

TappedDelayLine::TappedDelayLine(int lines, int taps)
    : taps_(taps),
      age_(Eigen::VectorXi::Constant(lines, taps)),
      phi_(Eigen::VectorXd::Zero(Eigen::Index{lines} * taps)) {
  if (lines < 1 || taps < 1) throw UsageError("TappedDelayLine: lines and taps must be >= 1");
}

const Eigen::VectorXd& TappedDelayLine::step(std::span<const bool> onsets) {
  if (static_cast<Eigen::Index>(onsets.size()) != age_.size()) {
    throw RuntimeFailure("TappedDelayLine: got " + std::to_string(onsets.size()) + " onsets for " +
                         std::to_string(age_.size()) + " lines");
  }
  phi_.setZero();
  for (Eigen::Index i = 0; i < age_.size(); ++i) {
    if (onsets[static_cast<std::size_t>(i)]) {
      age_[i] = 0;
    } else if (age_[i] < taps_) {
      ++age_[i];  // saturates at taps_ = inactive
    }
    if (age_[i] < taps_) phi_[i * taps_ + age_[i]] = 1.0;
  }
  return phi_;
}

}  // namespace cac::core

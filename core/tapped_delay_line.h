// The complete-serial-compound (tapped delay line) stimulus code of Pan et al. (2005): each
// stimulus owns a line of `taps` binary features; an onset sets feature 0 of its line and the
// active feature moves one tap per step until it falls off the end. A new onset restarts the
// line. Features are ordered line by line.
#pragma once

#include <span>

#include <Eigen/Core>

namespace cac::core {

class TappedDelayLine {
 public:
  // Throws cac::UsageError unless lines and taps are >= 1.
  TappedDelayLine(int lines, int taps);

  // Advances one step; `onsets[i]` starts line i at this step. Returns the feature vector.
  const Eigen::VectorXd& step(std::span<const bool> onsets);
  const Eigen::VectorXd& features() const { return phi_; }
  int size() const { return static_cast<int>(phi_.size()); }

 private:
  int taps_;
  Eigen::VectorXi age_;  // steps since each line's onset; >= taps_ when inactive
  Eigen::VectorXd phi_;
};

}  // namespace cac::core

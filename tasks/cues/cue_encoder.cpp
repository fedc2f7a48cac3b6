// Input codes of the two-cue stream: the paper's channels, a tapped delay line, or microstimuli.
#include "cac/tasks/cues/cue_encoder.h"

#include <algorithm>

namespace cac::tasks {

namespace {

// Microstimuli are tabulated for ages up to this many trial periods (cue 2 recurs within a few
// periods with overwhelming probability); older ages are computed on the fly.
constexpr int kTablePeriods = 8;

}  // namespace

CueEncoder::CueEncoder(InputCode code, const TwoCueParams& task, int csc_taps)
    : code_(code), ms_(task.microstimulus) {
  age_.fill(-1);
  switch (code) {
    case InputCode::Paper:
      size_ = kNumCueChannels;
      break;
    case InputCode::Csc:
      csc_.emplace(static_cast<int>(kTimedChannels.size()), csc_taps);
      size_ = csc_->size();
      break;
    case InputCode::Microstimulus: {
      count_ = ms_.count;
      size_ = count_ * static_cast<int>(kTimedChannels.size());
      table_ages_ = kTablePeriods * (task.trial_steps + task.gap_steps);
      auto table = std::make_shared<std::vector<double>>(static_cast<std::size_t>(table_ages_) *
                                                         static_cast<std::size_t>(count_));
      for (int a = 0; a < table_ages_; ++a) {
        ms_.features(a, std::span<double>(*table).subspan(
                            static_cast<std::size_t>(a) * static_cast<std::size_t>(count_),
                            static_cast<std::size_t>(count_)));
      }
      table_ = std::move(table);
      break;
    }
  }
  x_.assign(static_cast<std::size_t>(size_), 0.0);
}

std::span<const double> CueEncoder::encode(const CueObservation& o) {
  switch (code_) {
    case InputCode::Paper:
      return std::span<const double>(o.x);
    case InputCode::Csc: {
      std::array<bool, kTimedChannels.size()> onsets{};
      for (std::size_t i = 0; i < onsets.size(); ++i)
        onsets[i] = o.onset[static_cast<std::size_t>(kTimedChannels[i])];
      const Eigen::VectorXd& phi = csc_->step(onsets);
      return {phi.data(), static_cast<std::size_t>(phi.size())};
    }
    case InputCode::Microstimulus:
      break;
  }
  const auto n = static_cast<std::size_t>(count_);
  for (std::size_t i = 0; i < kTimedChannels.size(); ++i) {
    int& age = age_[i];
    if (o.onset[static_cast<std::size_t>(kTimedChannels[i])]) {
      age = 0;
    } else if (age >= 0) {
      ++age;
    }
    const std::span<double> out = std::span<double>(x_).subspan(i * n, n);
    if (age >= 0 && age < table_ages_) {
      const double* row = table_->data() + static_cast<std::size_t>(age) * n;
      std::copy(row, row + n, out.begin());
    } else {
      ms_.features(age, out);
    }
  }
  return x_;
}

}  // namespace cac::tasks

// Linear TD(lambda) over a tapped-delay-line stimulus code (Pan et al. 2005's model class).
#include "core/td_lambda.h"

#include <cmath>
#include <string>

#include "base/error.h"
#include "base/number.h"
#include "core/critic.h"

namespace cac::core {

void TdLambdaParams::validate() const {
  auto fail = [](const std::string& what) { throw UsageError("tdlambda." + what); };
  if (!(gamma >= 0.0 && gamma < 1.0)) fail("gamma: must be in [0, 1), got " + format_double(gamma));
  if (!(lambda >= 0.0 && lambda <= 1.0))
    fail("lambda: must be in [0, 1], got " + format_double(lambda));
  if (!(alpha >= 0.0 && std::isfinite(alpha)))
    fail("alpha: must be >= 0, got " + format_double(alpha));
  if (taps < 1) fail("taps: must be >= 1, got " + std::to_string(taps));
}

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

TdLambdaCritic::TdLambdaCritic(const TdLambdaParams& p, int n_features)
    : params_(p), w_(Eigen::VectorXd::Zero(n_features)), e_(Eigen::VectorXd::Zero(n_features)) {
  params_.validate();
  if (n_features < 1) throw UsageError("TdLambdaCritic: n_features must be >= 1");
}

void TdLambdaCritic::learn(double td) {
  w_.noalias() += (params_.alpha * td) * e_;
  if (!w_.allFinite())
    throw RuntimeFailure("tdlambda: weights diverged (NaN/inf); lower tdlambda.alpha");
}

double TdLambdaCritic::step(std::span<const double> phi, double reward) {
  if (static_cast<Eigen::Index>(phi.size()) != w_.size()) {
    throw RuntimeFailure("TdLambdaCritic: got " + std::to_string(phi.size()) +
                         " features, expected " + std::to_string(w_.size()));
  }
  const Eigen::Map<const Eigen::VectorXd> x(phi.data(), w_.size());
  const double v = w_.dot(x);
  last_td_ = intrinsic_reward(params_.gamma, /*reward_units=*/false, reward, v, value_);
  learn(last_td_);
  e_ *= params_.gamma * params_.lambda;
  e_ += x;
  value_ = v;
  return v;
}

void TdLambdaCritic::terminate(double reward) {
  last_td_ =
      intrinsic_reward(params_.gamma, /*reward_units=*/false, reward, 0.0, value_);  // V(T) = 0
  learn(last_td_);
  truncate();
}

void TdLambdaCritic::truncate() {
  e_.setZero();
  value_ = 0.0;
}

}  // namespace cac::core

// Linear TD(lambda) with accumulating traces, registered as the critic "tdlambda".
#include "cac/core/critics/td_lambda_critic.h"

#include <cmath>
#include <string>

#include "cac/base/error.h"
#include "cac/base/number.h"
#include "cac/base/params.h"
#include "cac/core/critics/part.h"
#include "cac/core/json_eigen.h"

namespace cac::core {

void TdLambdaParams::validate(std::string_view prefix) const {
  auto fail = [&](const std::string& what) { throw UsageError(std::string(prefix) + what); };
  if (!(lambda >= 0.0 && lambda <= 1.0))
    fail("lambda: must be in [0, 1], got " + format_double(lambda));
  if (!(alpha >= 0.0 && std::isfinite(alpha)))
    fail("alpha: must be >= 0, got " + format_double(alpha));
}

TdLambdaCritic::TdLambdaCritic(const TdLambdaParams& p, const CriticSetup& setup)
    : Critic("tdlambda", setup, /*reward_units=*/false),
      params_(p),
      w_(Eigen::VectorXd::Zero(setup.n_inputs)),
      e_(Eigen::VectorXd::Zero(setup.n_inputs)) {
  params_.validate();
}

void TdLambdaCritic::learn(double td) {
  w_.noalias() += (params_.alpha * td) * e_;
  if (!w_.allFinite())
    throw RuntimeFailure("tdlambda critic: weights diverged (NaN/inf); lower its alpha");
}

double TdLambdaCritic::step(std::span<const double> phi, double reward) {
  check_inputs(phi);
  const Eigen::Map<const Eigen::VectorXd> x(phi.data(), w_.size());
  const double v = w_.dot(x);
  last_td_ = td_error(reward, v, v_);
  learn(last_td_);
  e_ *= gamma() * params_.lambda;
  e_ += x;
  v_ = v;
  return v;
}

void TdLambdaCritic::terminate(double reward) {
  last_td_ = td_error(reward, 0.0, v_);  // V(T) = 0
  learn(last_td_);
  truncate();
  v_ = 0.0;
}

void TdLambdaCritic::truncate() { e_.setZero(); }

double TdLambdaCritic::predict(std::span<const double> phi) const {
  check_inputs(phi);
  return w_.dot(Eigen::Map<const Eigen::VectorXd>(phi.data(), w_.size()));
}

void TdLambdaCritic::set_step_sizes(double /*hidden_step*/, double output_step) {
  if (!(std::isfinite(output_step) && output_step >= 0.0)) {
    throw UsageError("tdlambda critic: step size must be finite and >= 0");
  }
  params_.alpha = output_step;
}

bool TdLambdaCritic::finite() const {
  return w_.allFinite() && e_.allFinite() && std::isfinite(v_);
}

std::unique_ptr<Critic> TdLambdaCritic::clone() const {
  return std::make_unique<TdLambdaCritic>(*this);
}

nlohmann::json TdLambdaCritic::constants() const {
  return {{"gamma", gamma()}, {"lambda", params_.lambda}, {"alpha", params_.alpha}};
}

nlohmann::json TdLambdaCritic::to_json() const {
  nlohmann::json j = kind_json();
  j["alpha"] = params_.alpha;
  j["weights"] = vector_to_json(w_);
  j["trace"] = vector_to_json(e_);
  j["last"] = {{"value", v_}, {"td", last_td_}};
  return j;
}

void TdLambdaCritic::from_json(const nlohmann::json& j) {
  require_kind(j);
  Eigen::VectorXd w = w_;
  Eigen::VectorXd e = Eigen::VectorXd::Zero(w_.size());
  vector_from_json(j, "weights", w);
  if (j.contains("trace")) vector_from_json(j, "trace", e);
  const double alpha = j.contains("alpha") ? number_from_json(j, "alpha") : params_.alpha;
  double v = 0.0;
  double td = 0.0;
  if (j.contains("last")) {
    v = number_from_json(j["last"], "value");
    td = number_from_json(j["last"], "td");
  }
  set_step_sizes(0.0, alpha);
  w_ = w;
  e_ = e;
  v_ = v;
  last_td_ = td;
}

CriticPart td_lambda_critic_part() {
  return critic_part<TdLambdaCritic, TdLambdaParams>(
      "tdlambda",
      "linear TD(lambda) with accumulating traces (Sutton 1988); on a delay-line code the "
      "two-cue task's baseline (Pan et al. 2005)");
}

}  // namespace cac::core

// The supervised-trace rule of one unit (docs/learner.md §1). The order of every floating-point
// operation is part of the contract: results are compared bit for bit across refactors.
#include "cac/core/supervised_trace.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "cac/base/error.h"
#include "cac/core/json_eigen.h"

namespace cac::core {

SupervisedTrace::SupervisedTrace(int inputs, const TraceRule& rule, double step)
    : rule_(rule),
      beta_(rule.gamma * rule.bootstrap_lambda),
      mix_(rule.gamma * (1.0 - rule.bootstrap_lambda) / (1.0 - rule.gamma)),
      eps_(step),
      theta_(Eigen::VectorXd::Zero(inputs)),
      e1_(Eigen::VectorXd::Zero(inputs)),
      e2_(Eigen::VectorXd::Zero(inputs)),
      synapse_power_(Eigen::VectorXd::Zero(rule.synapse_gain_max > 0.0 ? inputs : 0)) {}

void SupervisedTrace::accumulate_per_synapse(double y, double slope, const Eigen::VectorXd& x,
                                             double omega) {
  // Each synapse's weight depends on its own past (and this sample's input) only, as the
  // unit's NLMS weight does: a realizable fixed point is unchanged.
  const double g = beta_;
  const double c = eps_ / ((1.0 - rule_.gamma) * rule_.synapse_gain_max);
  double weighted = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double d = slope * x[i];  // dy/dtheta_i
    synapse_power_[i] = g * synapse_power_[i] + d * d;
    const double w = omega / (1.0 + c * synapse_power_[i]);
    e1_[i] = g * e1_[i] + (w * d) * y;
    e2_[i] = g * e2_[i] + w * d;
    weighted += w * d * d;
  }
  weighted_power_ = g * weighted_power_ + weighted;
}

void SupervisedTrace::apply_tail() {
  // Absorbing zero-reward tail: after a terminal step the rewards are 0 forever and so is the
  // output, so the later updates -eps*gamma^n*e1 (n >= 1, traces decaying, no new terms) sum to
  // -eps*gamma/(1-gamma)*e1. Ridge is not applied over the tail: infinitely many decays would
  // zero the weights. Bootstrapping: the later updates are -eps (1+a) beta^n e1 and sum to
  // -eps*beta/(1-gamma)*e1 (beta = gamma when lambda = 1).
  if (!rule_.terminal_tail) return;
  const double g = rule_.gamma;
  double coef = 0.0;
  switch (rule_.tail_rounding) {
    case TailRounding::StepTimesRatio:
      coef = eps_ * (beta_ / (1.0 - g));
      break;
    case TailRounding::StepGammaFirst:
      coef = eps_ * beta_ / (1.0 - g);
      break;
  }
  theta_ -= (coef * tail_scale()) * e1_;
}

double SupervisedTrace::tail_scale() const {
  if (rule_.tail_gain_max <= 0.0) return 1.0;
  const double gain = eps_ * beta_ / (1.0 - rule_.gamma) * weighted_power_;
  return gain > rule_.tail_gain_max ? rule_.tail_gain_max / gain : 1.0;
}

void SupervisedTrace::clear() {
  e1_.setZero();
  e2_.setZero();
  power_ = 0.0;
  weighted_power_ = 0.0;
  synapse_power_.setZero();
}

bool SupervisedTrace::finite() const {
  return theta_.allFinite() && e1_.allFinite() && e2_.allFinite() && std::isfinite(power_) &&
         std::isfinite(weighted_power_) && synapse_power_.allFinite();
}

void SupervisedTrace::set_state(const Eigen::VectorXd& e1, const Eigen::VectorXd& e2, double power,
                                double weighted_power) {
  e1_ = e1;
  e2_ = e2;
  power_ = power;
  weighted_power_ = weighted_power;
}

nlohmann::json SupervisedTrace::state_json() const {
  nlohmann::json j = {{"step", eps_},
                      {"weights", vector_to_json(theta_)},
                      {"e1", vector_to_json(e1_)},
                      {"e2", vector_to_json(e2_)},
                      {"power", power_},
                      {"weighted_power", weighted_power_}};
  // Only with per-synapse NLMS: every other unit's state stays as it was.
  if (synapse_power_.size() > 0) j["synapse_power"] = vector_to_json(synapse_power_);
  return j;
}

void SupervisedTrace::load_state(const nlohmann::json& j) {
  if (!j.is_object()) throw UsageError("unit: not a JSON object");
  Eigen::VectorXd w = theta_;
  vector_from_json(j, "weights", w);
  Eigen::VectorXd e1 = Eigen::VectorXd::Zero(w.size());
  Eigen::VectorXd e2 = e1;
  if (j.contains("e1")) vector_from_json(j, "e1", e1);
  if (j.contains("e2")) vector_from_json(j, "e2", e2);
  const double power = j.contains("power") ? number_from_json(j, "power") : 0.0;
  const double weighted =
      j.contains("weighted_power") ? number_from_json(j, "weighted_power") : power;
  const double step = j.contains("step") ? number_from_json(j, "step") : eps_;
  if (!(step >= 0.0)) throw UsageError("field 'step' must be >= 0");
  // Per-synapse powers (synapse_gain_max > 0 only; a state without them resumes with P_i = 0).
  Eigen::VectorXd syn = Eigen::VectorXd::Zero(synapse_power_.size());
  if (syn.size() > 0 && j.contains("synapse_power")) {
    vector_from_json(j, "synapse_power", syn);
    if ((syn.array() < 0.0).any()) throw UsageError("field 'synapse_power' holds a power < 0");
  }
  theta_ = w;
  synapse_power_ = syn;
  set_state(e1, e2, power, weighted);
  eps_ = step;
}

}  // namespace cac::core

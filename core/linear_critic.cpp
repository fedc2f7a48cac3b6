// Linear critic: y = w . [x, b], one supervised-trace unit with gradient [x, b].
#include "core/linear_critic.h"

#include <cmath>
#include <string>

#include "base/error.h"

namespace cac::core {

namespace {

const CascadeCriticParams& validated(const CascadeCriticParams& p) {
  p.validate();
  return p;
}

}  // namespace

LinearCritic::LinearCritic(const CascadeCriticParams& p, int n_inputs)
    : Critic(CriticKind::Linear, n_inputs),
      p_(validated(p)),
      target_scale_(p_.reward_units ? 1.0 / (1.0 - p_.gamma) : 1.0),
      unit_(n_inputs + 1, p_.trace_rule(p_.readout_gain_max, TailRounding::StepGammaFirst),
            p_.output_step) {
  xb_ = Eigen::VectorXd::Zero(n_inputs + 1);
  xb_[n_inputs] = p_.bias_input;
}

double LinearCritic::step(std::span<const double> x, double reward) {
  check_inputs(x);
  for (int i = 0; i < input_dim(); ++i) xb_[i] = x[static_cast<std::size_t>(i)];
  // Bootstrapped: the unit's own prediction of x(t) by the weights before this update.
  unit_.learn(target_scale_ * reward, unit_.bootstraps() ? unit_.net(xb_) : 0.0);
  v_ = unit_.net(xb_);
  unit_.accumulate(v_, 1.0, xb_, xb_.squaredNorm());
  return v_;
}

void LinearCritic::terminate(double reward) {
  unit_.learn(target_scale_ * reward, 0.0);  // the terminal state's value is 0
  unit_.apply_tail();                        // absorbing zero-reward tail, bounded by tail_gain_max
  truncate();
  v_ = 0.0;
}

void LinearCritic::truncate() { unit_.clear(); }

double LinearCritic::predict(std::span<const double> x) const {
  check_inputs(x);
  const Eigen::VectorXd& w = unit_.weights();
  double v = w[input_dim()] * xb_[input_dim()];
  for (int i = 0; i < input_dim(); ++i) v += w[i] * x[static_cast<std::size_t>(i)];
  return v;
}

void LinearCritic::set_step_sizes(double /*hidden_step*/, double output_step) {
  if (!std::isfinite(output_step) || output_step < 0.0) {
    throw UsageError("linear critic: step size must be finite and >= 0");
  }
  unit_.set_step(output_step);
}

bool LinearCritic::finite() const { return unit_.finite() && std::isfinite(v_); }

void LinearCritic::set_weights(const Eigen::VectorXd& w) {
  if (w.size() != unit_.inputs())
    throw RuntimeFailure("linear critic: set_weights with the wrong shape");
  unit_.weights() = w;
}

nlohmann::json LinearCritic::to_json() const {
  nlohmann::json j = {{"kind", std::string(enum_name(kind()))},
                      {"n_inputs", input_dim()},
                      {"output_step", unit_.step()},
                      {"weights", vector_to_json(unit_.weights())},
                      {"traces",
                       {{"e1", vector_to_json(unit_.trace1())},
                        {"e2", vector_to_json(unit_.trace2())},
                        {"power", unit_.power()},
                        {"weighted_power", unit_.weighted_power()}}},
                      {"last", {{"inputs", vector_to_json(xb_)}, {"value", v_}}}};
  if (p_.synapse_gain_max > 0.0)  // only then: every other critic's files stay as they were
    j["traces"]["synapse_power"] = vector_to_json(unit_.synapse_power());
  return j;
}

void LinearCritic::from_json(const nlohmann::json& j) {
  require_kind(j);
  Eigen::VectorXd w = unit_.weights();
  vector_from_json(j, "weights", w);
  Eigen::VectorXd e1 = Eigen::VectorXd::Zero(w.size());
  Eigen::VectorXd e2 = e1;
  double power = 0.0;
  double weighted = 0.0;
  Eigen::VectorXd syn = Eigen::VectorXd::Zero(p_.synapse_gain_max > 0.0 ? w.size() : 0);
  if (j.contains("traces")) {
    const auto& t = j["traces"];
    vector_from_json(t, "e1", e1);
    vector_from_json(t, "e2", e2);
    if (t.contains("power")) power = number_from_json(t, "power");
    // Files from before the linear critic had NLMS weighting: weighted power = power.
    weighted = t.contains("weighted_power") ? number_from_json(t, "weighted_power") : power;
    if (p_.synapse_gain_max > 0.0 && t.contains("synapse_power"))
      vector_from_json(t, "synapse_power", syn);
    if ((syn.array() < 0.0).any()) throw UsageError("field 'synapse_power' holds a power < 0");
  }
  Eigen::VectorXd xb = xb_;
  double v = 0.0;
  if (j.contains("last")) {
    vector_from_json(j["last"], "inputs", xb);
    v = number_from_json(j["last"], "value");
  }
  if (j.contains("output_step")) set_step_sizes(0.0, number_from_json(j, "output_step"));
  unit_.weights() = w;
  unit_.set_state(e1, e2, power, weighted);
  unit_.set_synapse_power(syn);
  xb_ = xb;
  v_ = v;
}

}  // namespace cac::core

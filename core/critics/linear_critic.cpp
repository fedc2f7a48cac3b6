// Linear critic: y = w . [x, b], one supervised-trace unit with gradient [x, b].
#include "cac/core/critics/linear_critic.h"

#include <cmath>
#include <string>

#include "cac/base/error.h"
#include "cac/base/number.h"
#include "cac/base/params.h"
#include "cac/core/critics/part.h"
#include "cac/core/json_eigen.h"

namespace cac::core {

namespace {

const LinearCriticParams& validated(const LinearCriticParams& p) {
  p.validate();
  return p;
}

}  // namespace

void LinearCriticParams::validate(std::string_view prefix) const {
  trace.validate(prefix);
  if (trace.step_rule == StepRule::Fixed) {
    if (!(std::isfinite(output_step) && output_step >= 0.0)) {
      throw UsageError(std::string(prefix) + "output_step: must be finite and >= 0, got " +
                       format_double(output_step));
    }
    check_ridge(trace.ridge, 0.0, output_step, prefix);
  }
}

LinearCritic::LinearCritic(const LinearCriticParams& p, const CriticSetup& setup)
    : Critic("linear", setup, p.trace.reward_units),
      p_(validated(p)),
      c_(trace_constants(p_.trace, setup, 0.0, p_.output_step)),
      unit_(setup.n_inputs + 1,
            c_.rule(p_.trace, p_.trace.readout_gain_max, TailRounding::StepGammaFirst),
            c_.readout_step) {
  xb_ = Eigen::VectorXd::Zero(setup.n_inputs + 1);
  xb_[setup.n_inputs] = p_.trace.bias_input;
}

double LinearCritic::step(std::span<const double> x, double reward) {
  check_inputs(x);
  for (int i = 0; i < input_dim(); ++i) xb_[i] = x[static_cast<std::size_t>(i)];
  // Bootstrapped: the unit's own prediction of x(t) by the weights before this update.
  unit_.learn(c_.target_scale * reward, unit_.bootstraps() ? unit_.net(xb_) : 0.0);
  v_ = unit_.net(xb_);
  unit_.accumulate(v_, 1.0, xb_, xb_.squaredNorm());
  return v_;
}

void LinearCritic::terminate(double reward) {
  unit_.learn(c_.target_scale * reward, 0.0);  // the terminal state's value is 0
  unit_.apply_tail();  // absorbing zero-reward tail, bounded by tail_gain_max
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

std::unique_ptr<Critic> LinearCritic::clone() const {
  return std::make_unique<LinearCritic>(*this);
}

nlohmann::json LinearCritic::constants() const {
  return {{"gamma", gamma()},
          {"output_step", unit_.step()},
          {"bootstrap_lambda", c_.bootstrap_lambda},
          {"reward_units", reward_units()}};
}

nlohmann::json LinearCritic::to_json() const {
  nlohmann::json j = kind_json();
  j["unit"] = unit_.state_json();
  j["last"] = {{"inputs", vector_to_json(xb_)}, {"value", v_}};
  return j;
}

void LinearCritic::from_json(const nlohmann::json& j) {
  require_kind(j);
  // 0.2.0's layout: the unit's fields at the top, its traces under "traces".
  nlohmann::json unit = j.contains("unit") ? j["unit"] : nlohmann::json::object();
  if (!j.contains("unit")) {
    if (j.contains("weights")) unit["weights"] = j["weights"];
    if (j.contains("output_step")) unit["step"] = j["output_step"];
    if (const auto t = j.find("traces"); t != j.end() && t->is_object()) unit.update(*t);
  }
  SupervisedTrace loaded = unit_;
  try {
    loaded.load_state(unit);
  } catch (const UsageError& e) {
    throw UsageError(std::string("unit: ") + e.what());
  }
  Eigen::VectorXd xb = xb_;
  double v = 0.0;
  if (j.contains("last")) {
    vector_from_json(j["last"], "inputs", xb);
    v = number_from_json(j["last"], "value");
  }
  unit_ = std::move(loaded);
  xb_ = xb;
  v_ = v;
}

CriticPart linear_critic_part() {
  return critic_part<LinearCritic, LinearCriticParams>(
      "linear", "one linear unit on the inputs, trained by the supervised-trace rule (ablation)");
}

}  // namespace cac::core

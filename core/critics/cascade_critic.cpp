// Neural cascade critic: supervised eligibility traces per unit, cascade residual targets for
// the hidden units, exact zero-reward tail at terminal steps. See docs/learner.md §1-2.
#include "cac/core/critics/cascade_critic.h"

#include <cmath>
#include <string>
#include <utility>

#include "cac/base/error.h"
#include "cac/base/number.h"
#include "cac/base/params.h"
#include "cac/core/critics/part.h"

namespace cac::core {

namespace {

bool finite_nonneg(double v) { return std::isfinite(v) && v >= 0.0; }

const CascadeCriticParams& validated(const CascadeCriticParams& p) {
  p.validate();
  return p;
}

// The unit states of a 0.2.0 save: row k of each gathered matrix is hidden unit k.
nlohmann::json unit_state(const RowMatrix& w, const RowMatrix& e1, const RowMatrix& e2,
                          const Eigen::VectorXd& power, Eigen::Index k, double step) {
  return {{"step", step},
          {"weights", vector_to_json(w.row(k).transpose())},
          {"e1", vector_to_json(e1.row(k).transpose())},
          {"e2", vector_to_json(e2.row(k).transpose())},
          {"power", power[k]},
          {"weighted_power", power[k]}};
}

// One matrix row per unit, gathered from `field` of each.
template <class Field>
RowMatrix unit_rows(const std::vector<SupervisedTrace>& units, Field field) {
  RowMatrix m(static_cast<Eigen::Index>(units.size()), units.front().inputs());
  for (std::size_t k = 0; k < units.size(); ++k) {
    m.row(static_cast<Eigen::Index>(k)) = field(units[k]).transpose();
  }
  return m;
}

}  // namespace

void CascadeCriticParams::validate(std::string_view prefix) const {
  require_param(hidden_units >= 1, prefix, "hidden_units",
                "must be >= 1, got " + std::to_string(hidden_units));
  require_param(hidden_units <= kMaxHiddenUnits, prefix, "hidden_units",
                std::to_string(hidden_units) + " exceeds the limit of " +
                    std::to_string(kMaxHiddenUnits) + " units");
  require_param(finite_nonneg(hidden_init_range), prefix, "hidden_init_range",
                "must be finite and >= 0, got " + format_double(hidden_init_range));
  require_param(std::isfinite(readout_bias), prefix, "readout_bias", "must be finite");
  require_param(std::isfinite(readout_init_first), prefix, "readout_init_first", "must be finite");
  require_param(std::isfinite(bootstrap_unit_ratio) && bootstrap_unit_ratio > 0.0, prefix,
                "bootstrap_unit_ratio",
                "must be finite and > 0 (1 = one lambda for every unit), got " +
                    format_double(bootstrap_unit_ratio));
  trace.validate(prefix);
  if (trace.step_rule == StepRule::Fixed) {
    require_param(finite_nonneg(hidden_step), prefix, "hidden_step",
                  "must be finite and >= 0, got " + format_double(hidden_step));
    require_param(finite_nonneg(output_step), prefix, "output_step",
                  "must be finite and >= 0, got " + format_double(output_step));
    check_ridge(trace.ridge, hidden_step, output_step, prefix);
  }
}

double CascadeCriticParams::unit_lambda(double lambda, int k) const {
  if (bootstrap_unit_ratio == 1.0 || hidden_units < 2) return lambda;
  const double f = static_cast<double>(k) / static_cast<double>(hidden_units - 1);
  return std::pow(lambda, std::pow(bootstrap_unit_ratio, f));
}

CascadeCritic::CascadeCritic(const CascadeCriticParams& p, const CriticSetup& setup, Rng& rng)
    : Critic("cascade", setup, p.trace.reward_units),
      p_(validated(p)),
      c_(trace_constants(p_.trace, setup, p_.hidden_step, p_.output_step)),
      act_(p_.activation),
      eps_h_(c_.hidden_step),
      readout_(p_.hidden_units + 1,
               c_.rule(p_.trace, p_.trace.readout_gain_max, TailRounding::StepTimesRatio),
               c_.readout_step) {
  const int hu = p_.hidden_units;
  const int n_inputs = setup.n_inputs;
  const int nb = n_inputs + 1;
  TraceRule hidden_rule = c_.rule(p_.trace, 0.0, TailRounding::StepTimesRatio);
  hidden_.reserve(static_cast<std::size_t>(hu));
  for (int k = 0; k < hu; ++k) {
    hidden_rule.bootstrap_lambda = p_.unit_lambda(c_.bootstrap_lambda, k);
    SupervisedTrace unit(nb, hidden_rule, eps_h_);
    for (int i = 0; i < nb; ++i)
      unit.weights()[i] = rng.uniform(-p_.hidden_init_range, p_.hidden_init_range);
    hidden_.push_back(std::move(unit));
  }
  readout_.weights()[0] = p_.readout_init_first;
  xb_ = Eigen::VectorXd::Zero(nb);
  xb_[n_inputs] = p_.trace.bias_input;
  h_ = Eigen::VectorXd::Zero(hu);
  dh_ = Eigen::VectorXd::Zero(hu);
  hb_ = Eigen::VectorXd::Zero(hu + 1);
  hb_[hu] = p_.readout_bias;
  hb_boot_ = hb_;
}

void CascadeCritic::learn(double reward, double bootstrap) {
  const double target = c_.target_scale * reward;
  // Hidden unit k is regressed on the residual rho_k = target - sum_{j<k} h_j, using the
  // siblings' current outputs (those of the last forward pass): the cascade-correlation step.
  // Bootstrapped, every unit's target is z = (target + a V(t)) / (1 + a) with the readout's
  // V(t) broadcast like the reward, and unit k's residual is z - sum_{j<k} h_j; the unit's
  // rule carries the factor 1 + a (1 + a = 1 exactly when lambda = 1). With a lambda per unit
  // (bootstrap_unit_ratio) unit k's a is its own: its target z_k mixes V(t) at its own weight.
  double predecessors = 0.0;
  for (std::size_t k = 0; k < hidden_.size(); ++k) {
    const double rho = target - (1.0 + hidden_[k].bootstrap_weight()) * predecessors;
    predecessors += h_[static_cast<Eigen::Index>(k)];
    hidden_[k].learn(rho, bootstrap);
  }
  readout_.learn(target, bootstrap);
}

double CascadeCritic::value_at_input() const {
  for (std::size_t k = 0; k < hidden_.size(); ++k)
    hb_boot_[static_cast<Eigen::Index>(k)] = activate(act_, hidden_[k].net(xb_));
  return readout_.net(hb_boot_);
}

double CascadeCritic::step(std::span<const double> x, double reward) {
  check_inputs(x);
  for (int i = 0; i < input_dim(); ++i) xb_[i] = x[static_cast<std::size_t>(i)];
  // The bootstrap V(t) by the weights before this update, as TD's r + gamma V(s').
  learn(reward, readout_.bootstraps() ? value_at_input() : 0.0);
  for (std::size_t k = 0; k < hidden_.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    const double z = hidden_[k].net(xb_);
    const ActivationPair phi = activate_both(act_, z);
    h_[i] = phi.value;
    dh_[i] = phi.derivative;
    hb_[i] = h_[i];
  }
  v_ = readout_.net(hb_);
  // Traces after the forward pass: e1 += y dy/dtheta, e2 += dy/dtheta (eqs. 2-3), with
  // dy/dtheta = phi'(z) [x, b] for a hidden unit and [h, b] for the readout.
  const double xb2 = xb_.squaredNorm();
  for (std::size_t k = 0; k < hidden_.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    hidden_[k].accumulate(h_[i], dh_[i], xb_, xb2);
  }
  readout_.accumulate(v_, 1.0, hb_, hb_.squaredNorm());
  return v_;
}

void CascadeCritic::terminate(double reward) {
  learn(reward, 0.0);  // the terminal state's value is 0
  // Absorbing zero-reward tail (SupervisedTrace::apply_tail): every unit's output after a
  // terminal step is 0 (V(T) = 0), so each residual is 0 too. With tail_gain_max > 0 each
  // unit's tail is bounded by its own power (docs/critic-study.md).
  for (auto& unit : hidden_) unit.apply_tail();
  readout_.apply_tail();
  clear_traces();
  h_.setZero();
  hb_.head(h_.size()).setZero();
  v_ = 0.0;
}

void CascadeCritic::truncate() { clear_traces(); }

void CascadeCritic::clear_traces() {
  for (auto& unit : hidden_) unit.clear();
  readout_.clear();
}

double CascadeCritic::predict(std::span<const double> x) const {
  check_inputs(x);
  Eigen::VectorXd xb = xb_;
  for (int i = 0; i < input_dim(); ++i) xb[i] = x[static_cast<std::size_t>(i)];
  Eigen::VectorXd hb = hb_;
  for (std::size_t k = 0; k < hidden_.size(); ++k)
    hb[static_cast<Eigen::Index>(k)] = activate(act_, hidden_[k].net(xb));
  return readout_.net(hb);
}

void CascadeCritic::set_step_sizes(double hidden_step, double output_step) {
  if (!finite_nonneg(hidden_step) || !finite_nonneg(output_step)) {
    throw UsageError("cascade critic: step sizes must be finite and >= 0");
  }
  eps_h_ = hidden_step;
  for (auto& unit : hidden_) unit.set_step(hidden_step);
  readout_.set_step(output_step);
}

bool CascadeCritic::finite() const {
  for (const auto& unit : hidden_) {
    if (!unit.finite()) return false;
  }
  return readout_.finite() && std::isfinite(v_);
}

RowMatrix CascadeCritic::hidden_weights() const {
  return unit_rows(
      hidden_, [](const SupervisedTrace& u) -> const auto& { return u.weights(); });
}
RowMatrix CascadeCritic::hidden_trace1() const {
  return unit_rows(
      hidden_, [](const SupervisedTrace& u) -> const auto& { return u.trace1(); });
}
RowMatrix CascadeCritic::hidden_trace2() const {
  return unit_rows(
      hidden_, [](const SupervisedTrace& u) -> const auto& { return u.trace2(); });
}

Eigen::VectorXd CascadeCritic::hidden_power() const {
  Eigen::VectorXd p(static_cast<Eigen::Index>(hidden_.size()));
  for (std::size_t k = 0; k < hidden_.size(); ++k)
    p[static_cast<Eigen::Index>(k)] = hidden_[k].power();
  return p;
}

void CascadeCritic::set_hidden_weights(const RowMatrix& u) {
  if (u.rows() != static_cast<Eigen::Index>(hidden_.size()) || u.cols() != input_dim() + 1) {
    throw RuntimeFailure("cascade critic: set_hidden_weights with the wrong shape");
  }
  for (std::size_t k = 0; k < hidden_.size(); ++k)
    hidden_[k].weights() = u.row(static_cast<Eigen::Index>(k)).transpose();
}

void CascadeCritic::set_readout_weights(const Eigen::VectorXd& w) {
  if (w.size() != readout_.inputs())
    throw RuntimeFailure("cascade critic: set_readout_weights with the wrong shape");
  readout_.weights() = w;
}

std::unique_ptr<Critic> CascadeCritic::clone() const {
  return std::make_unique<CascadeCritic>(*this);
}

nlohmann::json CascadeCritic::constants() const {
  return {{"gamma", gamma()},
          {"hidden_step", eps_h_},
          {"output_step", readout_.step()},
          {"bootstrap_lambda", c_.bootstrap_lambda},
          {"reward_units", reward_units()}};
}

nlohmann::json CascadeCritic::to_json() const {
  nlohmann::json j = kind_json();
  j["hidden_units"] = p_.hidden_units;
  nlohmann::json& hidden = j["hidden"] = nlohmann::json::array();
  for (const auto& unit : hidden_) hidden.push_back(unit.state_json());
  j["readout"] = readout_.state_json();
  j["last"] = {{"inputs", vector_to_json(xb_)}, {"hidden", vector_to_json(h_)}, {"value", v_}};
  return j;
}

nlohmann::json CascadeCritic::upgraded(const nlohmann::json& j) const {
  const auto hu = static_cast<Eigen::Index>(hidden_.size());
  RowMatrix u = hidden_weights();
  matrix_from_json(j, "hidden_weights", u);
  RowMatrix e1 = RowMatrix::Zero(hu, input_dim() + 1);
  RowMatrix e2 = e1;
  Eigen::VectorXd ph = Eigen::VectorXd::Zero(hu);
  nlohmann::json readout = {
      {"weights", j.contains("readout_weights") ? j["readout_weights"] : nlohmann::json()}};
  if (j.contains("traces")) {  // optional: without them the critic resumes at an episode start
    const auto& t = j["traces"];
    matrix_from_json(t, "hidden_e1", e1);
    matrix_from_json(t, "hidden_e2", e2);
    // The power traces came later: files without them load with P = 0.
    if (t.contains("hidden_power")) vector_from_json(t, "hidden_power", ph);
    for (const char* k : {"e1", "e2"}) {
      if (const auto it = t.find(std::string("readout_") + k); it != t.end()) readout[k] = *it;
    }
    if (t.contains("readout_power")) readout["power"] = t["readout_power"];
    if (t.contains("readout_weighted_power"))
      readout["weighted_power"] = t["readout_weighted_power"];
  }
  const double eh = j.contains("hidden_step") ? number_from_json(j, "hidden_step") : eps_h_;
  if (j.contains("output_step")) readout["step"] = j["output_step"];
  nlohmann::json out = j;
  out.erase("hidden_weights");
  out.erase("readout_weights");
  out.erase("traces");
  nlohmann::json& hidden = out["hidden"] = nlohmann::json::array();
  for (Eigen::Index k = 0; k < hu; ++k) hidden.push_back(unit_state(u, e1, e2, ph, k, eh));
  out["readout"] = readout;
  return out;
}

void CascadeCritic::from_json(const nlohmann::json& in) {
  require_kind(in);
  const nlohmann::json j = in.contains("hidden_weights") ? upgraded(in) : in;
  // Read into copies so a failed load leaves this critic unchanged.
  if (!j.contains("hidden") || !j["hidden"].is_array() || j["hidden"].size() != hidden_.size()) {
    throw UsageError("field 'hidden' must hold " + std::to_string(hidden_.size()) +
                     " units (wrong shape)");
  }
  std::vector<SupervisedTrace> hidden = hidden_;
  SupervisedTrace readout = readout_;
  for (std::size_t k = 0; k < hidden.size(); ++k) {
    try {
      hidden[k].load_state(j["hidden"][k]);
    } catch (const UsageError& e) {
      throw UsageError("hidden[" + std::to_string(k) + "]: " + e.what());
    }
  }
  if (!j.contains("readout")) throw UsageError("missing field 'readout'");
  try {
    readout.load_state(j["readout"]);
  } catch (const UsageError& e) {
    throw UsageError(std::string("readout: ") + e.what());
  }
  Eigen::VectorXd xb = xb_;
  Eigen::VectorXd h = Eigen::VectorXd::Zero(h_.size());
  double v = 0.0;
  if (j.contains("last")) {
    vector_from_json(j["last"], "inputs", xb);
    vector_from_json(j["last"], "hidden", h);
    v = number_from_json(j["last"], "value");
  }
  hidden_ = std::move(hidden);
  readout_ = std::move(readout);
  eps_h_ = hidden_.front().step();
  xb_ = xb;
  h_ = h;
  hb_.head(h_.size()) = h_;
  v_ = v;
}

CriticPart cascade_critic_part() {
  return critic_part<CascadeCritic, CascadeCriticParams>(
      "cascade",
      "the paper's neural cascade: H sibling nonlinear units and a linear readout, each "
      "trained by supervised eligibility traces (paper III-A/B)");
}

}  // namespace cac::core

// Neural cascade critic: supervised eligibility traces per unit, cascade residual targets for
// the hidden units, exact zero-reward tail at terminal steps. See docs/learner.md §1-2.
#include "core/cascade_critic.h"

#include <cmath>
#include <string>
#include <utility>

#include "base/error.h"
#include "base/number.h"

namespace cac::core {

namespace {

void require(bool ok, std::string_view prefix, const char* field, const std::string& why) {
  if (!ok) throw UsageError(std::string(prefix) + field + ": " + why);
}

bool finite_nonneg(double v) { return std::isfinite(v) && v >= 0.0; }

const CascadeCriticParams& validated(const CascadeCriticParams& p) {
  p.validate();
  return p;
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
  require(hidden_units >= 1, prefix, "hidden_units",
          "must be >= 1, got " + std::to_string(hidden_units));
  require(std::isfinite(gamma) && gamma > 0.0 && gamma < 1.0, prefix, "gamma",
          "must be in (0, 1), got " + format_double(gamma));
  require(finite_nonneg(hidden_step), prefix, "hidden_step",
          "must be finite and >= 0, got " + format_double(hidden_step));
  require(finite_nonneg(output_step), prefix, "output_step",
          "must be finite and >= 0, got " + format_double(output_step));
  require(finite_nonneg(ridge), prefix, "ridge",
          "must be finite and >= 0, got " + format_double(ridge));
  require(ridge * hidden_step < 1.0 && ridge * output_step < 1.0, prefix, "ridge",
          "ridge * step must be < 1 (the decay factor 1 - eps*lambda must stay positive)");
  require(finite_nonneg(hidden_init_range), prefix, "hidden_init_range",
          "must be finite and >= 0, got " + format_double(hidden_init_range));
  require(std::isfinite(bias_input), prefix, "bias_input", "must be finite");
  require(std::isfinite(readout_bias), prefix, "readout_bias", "must be finite");
  require(finite_nonneg(tail_gain_max), prefix, "tail_gain_max",
          "must be finite and >= 0 (0 = unbounded), got " + format_double(tail_gain_max));
  require(finite_nonneg(readout_gain_max), prefix, "readout_gain_max",
          "must be finite and >= 0 (0 = off), got " + format_double(readout_gain_max));
  require(std::isfinite(readout_init_first), prefix, "readout_init_first", "must be finite");
  require(std::isfinite(bootstrap_lambda) && bootstrap_lambda >= 0.0 && bootstrap_lambda <= 1.0,
          prefix, "bootstrap_lambda", "must be in [0, 1], got " + format_double(bootstrap_lambda));
  require(std::isfinite(bootstrap_dt_ref) && bootstrap_dt_ref > 0.0, prefix, "bootstrap_dt_ref",
          "must be finite and > 0 [s], got " + format_double(bootstrap_dt_ref));
  require(finite_nonneg(synapse_gain_max), prefix, "synapse_gain_max",
          "must be finite and >= 0 (0 = off), got " + format_double(synapse_gain_max));
  require(std::isfinite(bootstrap_unit_ratio) && bootstrap_unit_ratio > 0.0, prefix,
          "bootstrap_unit_ratio",
          "must be finite and > 0 (1 = one lambda for every unit), got " +
              format_double(bootstrap_unit_ratio));
}

double CascadeCriticParams::unit_lambda(int k) const {
  if (bootstrap_unit_ratio == 1.0 || hidden_units < 2) return bootstrap_lambda;
  const double f = static_cast<double>(k) / static_cast<double>(hidden_units - 1);
  return std::pow(bootstrap_lambda, std::pow(bootstrap_unit_ratio, f));
}

TraceRule CascadeCriticParams::trace_rule(double nlms_gain_max, TailRounding rounding) const {
  TraceRule r;
  r.gamma = gamma;
  r.ridge = ridge;
  r.terminal_tail = terminal_tail;
  r.tail_gain_max = tail_gain_max;
  r.nlms_gain_max = nlms_gain_max;
  r.synapse_gain_max = synapse_gain_max;
  r.tail_rounding = rounding;
  r.bootstrap_lambda = bootstrap_lambda;
  return r;
}

CascadeCritic::CascadeCritic(const CascadeCriticParams& p, int n_inputs, Rng& rng)
    : Critic(CriticKind::Cascade, n_inputs),
      p_(validated(p)),
      act_(p_.activation),
      eps_h_(p_.hidden_step),
      target_scale_(p_.reward_units ? 1.0 / (1.0 - p_.gamma) : 1.0),
      readout_(p_.hidden_units + 1,
               p_.trace_rule(p_.readout_gain_max, TailRounding::StepTimesRatio), p_.output_step) {
  const int hu = p_.hidden_units;
  const int nb = n_inputs + 1;
  TraceRule hidden_rule = p_.trace_rule(0.0, TailRounding::StepTimesRatio);
  hidden_.reserve(static_cast<std::size_t>(hu));
  for (int k = 0; k < hu; ++k) {
    hidden_rule.bootstrap_lambda = p_.unit_lambda(k);
    SupervisedTrace unit(nb, hidden_rule, eps_h_);
    for (int i = 0; i < nb; ++i)
      unit.weights()[i] = rng.uniform(-p_.hidden_init_range, p_.hidden_init_range);
    hidden_.push_back(std::move(unit));
  }
  readout_.weights()[0] = p_.readout_init_first;
  xb_ = Eigen::VectorXd::Zero(nb);
  xb_[n_inputs] = p_.bias_input;
  h_ = Eigen::VectorXd::Zero(hu);
  dh_ = Eigen::VectorXd::Zero(hu);
  hb_ = Eigen::VectorXd::Zero(hu + 1);
  hb_[hu] = p_.readout_bias;
  hb_boot_ = hb_;
}

void CascadeCritic::learn(double reward, double bootstrap) {
  const double target = target_scale_ * reward;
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

nlohmann::json CascadeCritic::to_json() const {
  nlohmann::json j = {
      {"kind", std::string(enum_name(kind()))},
      {"n_inputs", input_dim()},
      {"hidden_units", p_.hidden_units},
      {"hidden_step", eps_h_},
      {"output_step", readout_.step()},
      {"hidden_weights", matrix_to_json(hidden_weights())},
      {"readout_weights", vector_to_json(readout_.weights())},
      {"traces",
       {{"hidden_e1", matrix_to_json(hidden_trace1())},
        {"hidden_e2", matrix_to_json(hidden_trace2())},
        {"readout_e1", vector_to_json(readout_.trace1())},
        {"readout_e2", vector_to_json(readout_.trace2())},
        {"hidden_power", vector_to_json(hidden_power())},
        {"readout_power", readout_.power()},
        {"readout_weighted_power", readout_.weighted_power()}}},
      {"last", {{"inputs", vector_to_json(xb_)}, {"hidden", vector_to_json(h_)}, {"value", v_}}}};
  if (p_.synapse_gain_max > 0.0) {  // only then: the files of every other critic stay as they were
    j["traces"]["hidden_synapse_power"] = matrix_to_json(unit_rows(
        hidden_, [](const SupervisedTrace& u) -> const auto& { return u.synapse_power(); }));
    j["traces"]["readout_synapse_power"] = vector_to_json(readout_.synapse_power());
  }
  return j;
}

void CascadeCritic::from_json(const nlohmann::json& j) {
  require_kind(j);
  // Read into copies so a failed load leaves this critic unchanged.
  const auto hu = static_cast<Eigen::Index>(hidden_.size());
  RowMatrix u = hidden_weights();
  Eigen::VectorXd w = readout_.weights();
  matrix_from_json(j, "hidden_weights", u);
  vector_from_json(j, "readout_weights", w);
  RowMatrix e1h = RowMatrix::Zero(hu, input_dim() + 1);
  RowMatrix e2h = e1h;
  Eigen::VectorXd e1o = Eigen::VectorXd::Zero(w.size());
  Eigen::VectorXd e2o = e1o;
  Eigen::VectorXd ph = Eigen::VectorXd::Zero(hu);
  double po = 0.0;
  double pwo = 0.0;
  // Per-synapse powers (synapse_gain_max > 0 only; a file without them resumes with P_i = 0).
  const bool per_synapse = p_.synapse_gain_max > 0.0;
  RowMatrix sph = RowMatrix::Zero(per_synapse ? hu : 0, input_dim() + 1);
  Eigen::VectorXd spo = Eigen::VectorXd::Zero(per_synapse ? w.size() : 0);
  if (j.contains("traces")) {  // optional: without them the critic resumes at an episode start
    const auto& t = j["traces"];
    matrix_from_json(t, "hidden_e1", e1h);
    matrix_from_json(t, "hidden_e2", e2h);
    vector_from_json(t, "readout_e1", e1o);
    vector_from_json(t, "readout_e2", e2o);
    // The power traces came later; files without them load with P = 0 (used by
    // tail_gain_max only).
    if (t.contains("hidden_power")) vector_from_json(t, "hidden_power", ph);
    if (t.contains("readout_power")) po = number_from_json(t, "readout_power");
    pwo = po;
    if (t.contains("readout_weighted_power")) pwo = number_from_json(t, "readout_weighted_power");
    if (p_.synapse_gain_max > 0.0 && t.contains("hidden_synapse_power")) {
      matrix_from_json(t, "hidden_synapse_power", sph);
      vector_from_json(t, "readout_synapse_power", spo);
      if ((sph.array() < 0.0).any() || (spo.array() < 0.0).any())
        throw UsageError("field 'hidden_synapse_power'/'readout_synapse_power' holds a power < 0");
    }
  }
  Eigen::VectorXd xb = xb_;
  Eigen::VectorXd h = Eigen::VectorXd::Zero(h_.size());
  double v = 0.0;
  if (j.contains("last")) {
    vector_from_json(j["last"], "inputs", xb);
    vector_from_json(j["last"], "hidden", h);
    v = number_from_json(j["last"], "value");
  }
  const double eh = j.contains("hidden_step") ? number_from_json(j, "hidden_step") : eps_h_;
  const double eo =
      j.contains("output_step") ? number_from_json(j, "output_step") : readout_.step();
  set_step_sizes(eh, eo);
  for (Eigen::Index k = 0; k < hu; ++k) {
    auto& unit = hidden_[static_cast<std::size_t>(k)];
    unit.weights() = u.row(k).transpose();
    unit.set_state(e1h.row(k).transpose(), e2h.row(k).transpose(), ph[k], ph[k]);
    if (per_synapse) unit.set_synapse_power(sph.row(k).transpose());
  }
  readout_.weights() = w;
  readout_.set_state(e1o, e2o, po, pwo);
  if (per_synapse) readout_.set_synapse_power(spo);
  xb_ = xb;
  h_ = h;
  hb_.head(h_.size()) = h_;
  v_ = v;
}

}  // namespace cac::core

// RL-neuron actor: node perturbation with eligibility traces (REINFORCE for Gaussian units).
#include "cac/core/actor.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "cac/base/error.h"

namespace cac::core {

namespace {

// Every emitted action lies in [-1, 1]; tasks scale it (e.g. a_max * out).
constexpr double kActionBound = 1.0;

}  // namespace

Actor::Actor(const ActorParams& p, int n_inputs, int n_outputs, Rng& rng)
    : p_(p), act_(p.activation), n_inputs_(n_inputs), n_bias_(p.bias_input ? 1 : 0) {
  p_.validate();
  if (p_.time_rule != ActorTimeRule::PerStep)
    throw UsageError("actor: the constants must be per step (effective_actor_params)");
  if (n_inputs < 1)
    throw UsageError("actor: n_inputs must be >= 1, got " + std::to_string(n_inputs));
  if (n_outputs < 1)
    throw UsageError("actor: n_outputs must be >= 1, got " + std::to_string(n_outputs));
  const int nh = p_.hidden_units;
  const int in_h = n_inputs + n_bias_;
  const int in_o = (nh > 0 ? nh : n_inputs) + n_bias_;
  auto init = [&](RowMatrix& w, int rows, int cols) {
    w.resize(rows, cols);
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < cols; ++j) {
        w(i, j) = p_.init_weight_range > 0.0
                      ? rng.uniform(-p_.init_weight_range, p_.init_weight_range)
                      : 0.0;
      }
    }
  };
  init(wh_, nh, in_h);
  init(wo_, n_outputs, in_o);
  noise_rng_ = rng.split();
  eh_ = RowMatrix::Zero(nh, in_h);
  eo_ = RowMatrix::Zero(n_outputs, in_o);
  gh_ = eh_;
  go_ = eo_;
  zh_ = Eigen::VectorXd::Zero(in_h);
  if (n_bias_) zh_[n_inputs] = p_.bias_value;
  yh_ = Eigen::VectorXd::Zero(nh);
  sh_ = yh_;
  zo_ = Eigen::VectorXd::Zero(in_o);
  if (n_bias_) zo_[in_o - 1] = p_.bias_value;
  yo_ = Eigen::VectorXd::Zero(n_outputs);
  so_ = yo_;
}

// step() is learning_rate until a catch, so the constant schedule is the old rule bit for bit.
void Actor::learn(double r_int) { apply_step(step() * r_int); }

// (epsilon_a f) r_int: with f = 1 the product is epsilon_a r_int exactly, so learn()'s step.
void Actor::learn_at_failure(double r_int) { apply_step((step() * p_.failure_step_scale) * r_int); }

void Actor::end_of_episode(double episode_return) {
  if (p_.step_schedule == ActorStepSchedule::Caught && explore_ &&
      episode_return >= p_.catch_return) {
    caught_ = true;
  }
}

void Actor::apply_step(double step) {
  wh_ += step * eh_;
  wo_ += step * eo_;
  // The bound is applied after the step, per synapse, so a weight at +B under a negative step
  // moves inward by exactly that step, and off (0) leaves the rule untouched.
  // std::clamp keeps a NaN a NaN, so finite() still sees a diverged actor.
  if (const double b = p_.weight_bound; b > 0.0) {
    for (RowMatrix* w : {&wh_, &wo_}) {
      double* x = w->data();
      for (Eigen::Index i = 0; i < w->size(); ++i) x[i] = std::clamp(x[i], -b, b);
    }
  }
}

void Actor::layer_forward(const RowMatrix& w, const Eigen::VectorXd& z, RowMatrix& e,
                          Eigen::VectorXd& y, Eigen::VectorXd& sigma, RowMatrix& g_prev) {
  const double g = p_.trace_decay;
  const double rho = p_.noise_correlation;
  for (Eigen::Index j = 0; j < w.rows(); ++j) {
    const double a = w.row(j).dot(z);
    if (!explore_) {
      y[j] = activate(act_, a);
      sigma[j] = 0.0;
      continue;
    }
    // An exploring unit needs phi and phi' (one tanh for both, bit for bit the same values).
    const ActivationPair phi = activate_both(act_, a);
    y[j] = phi.value;
    const double d = phi.derivative;
    if (rho == 0.0 || noise_fresh_) {
      sigma[j] = p_.noise_std * noise_rng_.normal();
      // Eq. 8: the characteristic eligibility of a Gaussian unit, up to the folded 1/s^2.
      e.row(j) = g * e.row(j) + (sigma[j] * d) * z.transpose();
      if (rho != 0.0) g_prev.row(j) = d * z.transpose();
    } else {
      // AR(1): only the innovation nu is new. With a(t) = y(t) + sigma(t), nu = (a(t) - y(t)) -
      // rho (a(t-1) - y(t-1)) ~ N(0, (1-rho^2) s^2), so the score of the mean parameters is
      // nu / ((1-rho^2) s^2) (dy(t) - rho dy(t-1)); 1/s^2 stays folded into epsilon_a.
      const double var = 1.0 - rho * rho;
      const double nu = std::sqrt(var) * p_.noise_std * noise_rng_.normal();
      sigma[j] = rho * sigma[j] + nu;
      e.row(j) = g * e.row(j) + (nu / var) * (d * z.transpose() - rho * g_prev.row(j));
      g_prev.row(j) = d * z.transpose();
    }
  }
}

void Actor::act(std::span<const double> x, std::span<double> out) {
  if (static_cast<int>(x.size()) != n_inputs_ ||
      static_cast<Eigen::Index>(out.size()) != wo_.rows()) {
    throw RuntimeFailure("actor: got " + std::to_string(x.size()) + " inputs and " +
                         std::to_string(out.size()) + " outputs, expected " +
                         std::to_string(n_inputs_) + " and " + std::to_string(wo_.rows()));
  }
  if (wh_.rows() > 0) {
    for (int i = 0; i < n_inputs_; ++i) zh_[i] = x[static_cast<std::size_t>(i)];
    layer_forward(wh_, zh_, eh_, yh_, sh_, gh_);
    for (Eigen::Index j = 0; j < wh_.rows(); ++j) zo_[j] = yh_[j] + sh_[j];
  } else {
    for (int i = 0; i < n_inputs_; ++i) zo_[i] = x[static_cast<std::size_t>(i)];
  }
  layer_forward(wo_, zo_, eo_, yo_, so_, go_);
  if (explore_) noise_fresh_ = false;
  for (Eigen::Index j = 0; j < wo_.rows(); ++j) {
    out[static_cast<std::size_t>(j)] = std::clamp(yo_[j] + so_[j], -kActionBound, kActionBound);
  }
}

void Actor::reset_traces() {
  eh_.setZero();
  eo_.setZero();
  noise_fresh_ = true;  // traces and AR(1) noise restart together (episode ends, switches)
}

void Actor::set_exploration(bool on) {
  if (on != explore_) reset_traces();
  explore_ = on;
}

bool Actor::finite() const {
  return wh_.allFinite() && wo_.allFinite() && eh_.allFinite() && eo_.allFinite();
}

void Actor::set_output_weights(const RowMatrix& w) {
  if (w.rows() != wo_.rows() || w.cols() != wo_.cols()) {
    throw RuntimeFailure("actor: set_output_weights with the wrong shape");
  }
  wo_ = w;
}

void Actor::set_hidden_weights(const RowMatrix& w) {
  if (w.rows() != wh_.rows() || w.cols() != wh_.cols()) {
    throw RuntimeFailure("actor: set_hidden_weights with the wrong shape");
  }
  wh_ = w;
}

nlohmann::json Actor::to_json() const {
  nlohmann::json j = {
      {"n_inputs", n_inputs_},
      {"n_outputs", wo_.rows()},
      {"hidden_units", wh_.rows()},
      {"hidden_weights", matrix_to_json(wh_)},
      {"output_weights", matrix_to_json(wo_)},
      {"traces", {{"hidden", matrix_to_json(eh_)}, {"output", matrix_to_json(eo_)}}},
      {"exploration", explore_},
      {"noise_rng", rng_to_json(noise_rng_)}};
  if (p_.step_schedule == ActorStepSchedule::Caught) j["caught"] = caught_;
  if (p_.noise_correlation > 0.0) {  // the AR(1) noise's state, so that it continues exactly
    j["ar1_noise"] = {{"fresh", noise_fresh_},
                      {"hidden_noise", vector_to_json(sh_)},
                      {"output_noise", vector_to_json(so_)},
                      {"hidden_score", matrix_to_json(gh_)},
                      {"output_score", matrix_to_json(go_)}};
  }
  return j;
}

void Actor::from_json(const nlohmann::json& j) {
  if (!j.is_object()) throw UsageError("actor: not a JSON object");
  RowMatrix wh = wh_, wo = wo_;
  matrix_from_json(j, "hidden_weights", wh);
  matrix_from_json(j, "output_weights", wo);
  RowMatrix eh = RowMatrix::Zero(wh_.rows(), wh_.cols());
  RowMatrix eo = RowMatrix::Zero(wo_.rows(), wo_.cols());
  if (j.contains("traces")) {
    matrix_from_json(j["traces"], "hidden", eh);
    matrix_from_json(j["traces"], "output", eo);
  }
  bool explore = explore_;
  if (j.contains("exploration")) {
    if (!j["exploration"].is_boolean()) throw UsageError("field 'exploration' is not a boolean");
    explore = j["exploration"].get<bool>();
  }
  bool caught = false;  // a state without the latch (constant schedule, older files): not caught
  if (j.contains("caught")) {
    if (!j["caught"].is_boolean()) throw UsageError("field 'caught' is not a boolean");
    if (p_.step_schedule != ActorStepSchedule::Caught && j["caught"].get<bool>()) {
      throw UsageError("field 'caught' is true, but this actor's step_schedule is constant");
    }
    caught = j["caught"].get<bool>();
  }
  if (j.contains("noise_rng")) noise_rng_.set_state(rng_from_json(j["noise_rng"], "noise_rng"));
  if (j.contains("ar1_noise")) read_ar1_noise(j["ar1_noise"]);
  wh_ = wh;
  wo_ = wo;
  eh_ = eh;
  eo_ = eo;
  explore_ = explore;
  caught_ = caught;
}

void Actor::read_ar1_noise(const nlohmann::json& a) {
  if (!a.is_object() || !a.contains("fresh") || !a["fresh"].is_boolean()) {
    throw UsageError("field 'ar1_noise' is malformed");
  }
  Eigen::VectorXd nh = sh_, no = so_;
  RowMatrix gh = gh_, go = go_;
  vector_from_json(a, "hidden_noise", nh);
  vector_from_json(a, "output_noise", no);
  matrix_from_json(a, "hidden_score", gh);
  matrix_from_json(a, "output_score", go);
  noise_fresh_ = a["fresh"].get<bool>();
  sh_ = nh;
  so_ = no;
  gh_ = gh;
  go_ = go;
}

}  // namespace cac::core

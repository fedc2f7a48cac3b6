// The reinforcement-learning-neuron actor (paper §III-C): Gaussian node-perturbation units
// whose eligibility traces correlate their own noise with their input; every unit learns from
// the same broadcast scalar r_int. Optional hidden layer of such units, no backpropagation.
#pragma once

#include <span>
#include <string_view>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "cac/base/rng.h"
#include "cac/core/activation.h"
#include "cac/core/actor_params.h"
#include "cac/core/json_eigen.h"

namespace cac::core {

class Actor {
 public:
  // Initial weights from `rng`; the actor then takes its own noise stream rng.split(). `p` is
  // per step (effective_actor_params makes it so).
  Actor(const ActorParams& p, int n_inputs, int n_outputs, Rng& rng);

  // w_j <- w_j + epsilon_a * r_int * e_j, with the traces up to t-1; then, with weight_bound
  // B > 0, each weight clipped to [-B, B].
  void learn(double r_int);
  // The same update at a failure (a terminated episode's last step), its step scaled by
  // failure_step_scale f: epsilon_a * f * r_int * e_j, then the bound. f = 1 is learn().
  void learn_at_failure(double r_int);
  // The step schedule (actor.step_schedule): an exploring episode has ended with summed reward
  // G. Under "caught" the first G >= catch_return latches the step to caught_learning_rate for
  // every later update; under "constant", or with exploration off, nothing changes.
  void end_of_episode(double episode_return);
  bool caught() const { return caught_; }
  double step() const { return caught_ ? p_.caught_learning_rate : p_.learning_rate; }
  // Forward: y = phi(w.z), fresh noise sigma, out = clip(y + sigma, -1, 1); then the trace
  // e <- gamma_a e + sigma * phi'(w.z) * z. Hidden units emit y + sigma unclipped.
  // With exploration off: sigma = 0 and the traces are not updated. Allocation-free.
  void act(std::span<const double> x, std::span<double> out);
  void reset_traces();
  // Off => sigma = 0, no trace update; switching clears the traces so that learn() cannot
  // apply stale eligibility from before the switch.
  void set_exploration(bool on);
  bool exploration() const { return explore_; }

  int input_dim() const { return n_inputs_; }
  int output_dim() const { return static_cast<int>(wo_.rows()); }
  int hidden_units() const { return static_cast<int>(wh_.rows()); }
  const ActorParams& params() const { return p_; }
  bool finite() const;

  // Rows are units; the last column is the bias weight when bias_input is on. Output units
  // read the hidden units' emitted values when there is a hidden layer, else the inputs.
  const RowMatrix& output_weights() const { return wo_; }
  const RowMatrix& hidden_weights() const { return wh_; }
  const RowMatrix& output_trace() const { return eo_; }
  const RowMatrix& hidden_trace() const { return eh_; }
  const Eigen::VectorXd& last_output_noise() const { return so_; }  // sigma of the last act
  const Eigen::VectorXd& last_output_mean() const { return yo_; }   // phi(w.z) of the last act
  const Eigen::VectorXd& last_output_input() const { return zo_; }  // z of the output units
  void set_output_weights(const RowMatrix& w);
  void set_hidden_weights(const RowMatrix& w);

  // Weights, traces and the noise generator's state, so a restored actor continues exactly.
  nlohmann::json to_json() const;
  void from_json(const nlohmann::json& j);  // same shape required; UsageError on a problem

 private:
  // w <- w + step * e in both layers, then the bound.
  void apply_step(double step);
  // One layer: y = phi(W z), sigma ~ N(0, s^2), E <- gamma E + (sigma .* phi') z^T. With
  // noise_correlation rho > 0, sigma is AR(1) and E takes the innovation's score, which needs
  // the last step's phi' z^T (g_prev).
  void layer_forward(const RowMatrix& w, const Eigen::VectorXd& z, RowMatrix& e, Eigen::VectorXd& y,
                     Eigen::VectorXd& sigma, RowMatrix& g_prev);
  // The "ar1_noise" part of from_json (noise state and last scores); UsageError if malformed.
  void read_ar1_noise(const nlohmann::json& a);

  ActorParams p_;
  Activation act_;
  int n_inputs_;
  int n_bias_;  // 1 if bias_input else 0
  bool explore_ = true;
  bool caught_ = false;      // the step schedule's latch (only "caught" sets it)
  bool noise_fresh_ = true;  // AR(1) noise: the next draw starts the process (stationary)
  Rng noise_rng_;
  RowMatrix wh_, eh_;  // hidden layer (0 rows if none)
  RowMatrix wo_, eo_;  // output layer
  RowMatrix gh_, go_;  // last step's phi' z^T per unit (used only with noise_correlation > 0)
  // Preallocated buffers of the last act().
  Eigen::VectorXd zh_;  // [x, bias?] input of the hidden layer
  Eigen::VectorXd yh_, sh_;
  Eigen::VectorXd zo_;  // input of the output layer
  Eigen::VectorXd yo_, so_;
};

}  // namespace cac::core

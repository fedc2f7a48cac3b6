// The one interface of the critics (registered in core/critics/registry.h: cascade, linear,
// none, tdlambda), so an agent or the two-cue task drives any of them, and the TD error the
// actor-critic coupling and the tasks share.
#pragma once

#include <memory>
#include <span>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

namespace cac::core {

// The TD error, the intrinsic reward of the actor-critic coupling (spec §4, paper eq. 10); the
// one place it is written:
//   reward units:     r + gamma*V(t) - V(t-1)
//   normalized units: (1-gamma)*r + gamma*V(t) - V(t-1)
// with V(t) = 0 after a terminal step.
inline double intrinsic_reward(double gamma, bool reward_units, double reward, double v,
                               double v_prev) {
  const double r_scaled = reward_units ? reward : (1.0 - gamma) * reward;
  return r_scaled + gamma * v - v_prev;
}

// What a critic is built for: its inputs, its discount, and the control period at which its
// parameters given in seconds are read.
struct CriticSetup {
  int n_inputs = 1;
  double gamma = 0.98;  // [per step] discount of the TD error and of the traces, in (0, 1)
  double dt = 0.0;      // [s] control period; 0: no clock, every parameter is per step
  // The trace critics' step sizes times this (the coded critic's inner one reads a code of
  // small |x|^2, which needs larger steps) [1].
  double step_gain = 1.0;
};

// A reward predictor. Protocol per episode: step() for every observation x(0..T-1) (r(0) = 0),
// then either terminate(r(T)) at a failure, or step(x(T), r(T)) followed by truncate() at a
// time-out. The supervised-trace critics follow docs/learner.md §1, TD(lambda) Sutton (1988).
class Critic {
 public:
  virtual ~Critic() = default;
  std::string_view kind() const { return kind_; }  // its registered name
  int input_dim() const { return n_inputs_; }
  double gamma() const { return gamma_; }
  bool reward_units() const { return reward_units_; }  // V in reward units, else normalized
  double value() const { return v_; }                  // V(t) of the last step()
  // intrinsic_reward in this critic's units.
  double td_error(double reward, double v, double v_prev) const {
    return intrinsic_reward(gamma_, reward_units_, reward, v, v_prev);
  }
  // Learner step t: r(t) arrived together with x(t). Learn from r(t) with the traces up to
  // t-1, then forward V(t) from x(t), then update the traces. Returns V(t).
  virtual double step(std::span<const double> x, double reward) = 0;
  // Terminal step T: learn from r(T), apply the absorbing zero-reward tail, clear the traces.
  // value() is 0 afterwards (V(T) = 0 by definition of a terminal state).
  virtual void terminate(double reward) = 0;
  // Time-out: clear the traces without a tail (the future is unknown). value() is kept.
  virtual void truncate() = 0;
  // V for x with the current weights, changing nothing (for probes and tests; may allocate).
  virtual double predict(std::span<const double> x) const = 0;
  // Changes the step sizes at run time (schedules, freezing); a critic with one step size
  // takes output_step. Units as in its params.
  virtual void set_step_sizes(double hidden_step, double output_step) = 0;
  virtual bool finite() const = 0;                    // false if any weight or trace is NaN/inf
  virtual std::unique_ptr<Critic> clone() const = 0;  // an independent copy (probes)
  virtual nlohmann::json to_json() const = 0;         // weights, traces and last outputs
  // Restores what to_json() wrote into a critic of the same kind and shape (and the layout of
  // earlier versions); throws cac::UsageError describing the problem (missing field, wrong
  // shape, non-finite value).
  virtual void from_json(const nlohmann::json& j) = 0;
  // The per-step constants it runs with (discount, step sizes, ...), for readers of a save.
  virtual nlohmann::json constants() const = 0;

 protected:
  // Throws cac::UsageError "<kind> critic: n_inputs must be >= 1, got N" or naming a discount
  // outside (0, 1).
  Critic(std::string_view kind, const CriticSetup& setup, bool reward_units);
  Critic(const Critic&) = default;
  Critic& operator=(const Critic&) = default;
  // Throws cac::RuntimeFailure "<kind> critic: got N inputs, expected M" unless x fits.
  void check_inputs(std::span<const double> x) const;
  // Throws cac::UsageError "critic: expected kind 'K'" unless j is an object whose "kind" is
  // this critic's: what every from_json checks first.
  void require_kind(const nlohmann::json& j) const;
  nlohmann::json kind_json() const;  // {"kind": K, "n_inputs": N}

  double v_ = 0.0;

 private:
  std::string_view kind_;
  int n_inputs_;
  double gamma_;
  bool reward_units_;
};

}  // namespace cac::core

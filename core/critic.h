// The common interface of the critics (cascade, linear, none), so agents switch critic kind by
// one enum parameter, and the TD error / intrinsic reward shared by agents, TD(lambda) and tasks.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>

#include <nlohmann/json.hpp>

#include "base/enum_names.h"
#include "base/rng.h"

namespace cac::core {

struct CascadeCriticParams;

enum class CriticKind {
  Cascade,  // the neural cascade (core/cascade_critic.h)
  Linear,   // one linear unit on the inputs (core/linear_critic.h)
  None,     // V == 0 (NullCritic)
  Coded,    // an inner critic on a Gaussian grid code of its own (core/coded_critic.h)
};
constexpr auto enum_names(CriticKind) {
  return std::array{EnumName{CriticKind::Cascade, "cascade"},
                    EnumName{CriticKind::Linear, "linear"}, EnumName{CriticKind::None, "none"},
                    EnumName{CriticKind::Coded, "coded"}};
}
constexpr std::string_view enum_noun(CriticKind) { return "critic"; }

// A reward predictor trained by the supervised-trace rule (docs/learner.md §1).
// Protocol per episode: step() for every observation x(0..T-1) (r(0) = 0), then either
// terminate(r(T)) at a failure, or step(x(T), r(T)) followed by truncate() at a time-out.
class Critic {
 public:
  virtual ~Critic() = default;
  CriticKind kind() const { return kind_; }
  int input_dim() const { return n_inputs_; }
  double value() const { return v_; }  // V(t) of the last step()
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
  // Changes the step sizes at run time (schedules, freezing). Units as in the params.
  virtual void set_step_sizes(double hidden_step, double output_step) = 0;
  virtual bool finite() const = 0;             // false if any weight or trace is NaN/inf
  virtual nlohmann::json to_json() const = 0;  // weights, traces and last outputs
  // Restores what to_json() wrote into a critic of the same kind and shape; throws
  // cac::UsageError describing the problem (missing field, wrong shape, non-finite value).
  virtual void from_json(const nlohmann::json& j) = 0;

 protected:
  // Throws cac::UsageError "<kind> critic: n_inputs must be >= 1, got N".
  Critic(CriticKind kind, int n_inputs);
  // Throws cac::RuntimeFailure "<kind> critic: got N inputs, expected M" unless x fits.
  void check_inputs(std::span<const double> x) const;
  // Throws cac::UsageError "critic: expected kind 'K'" unless j is an object whose "kind" is
  // this critic's: what every from_json checks first.
  void require_kind(const nlohmann::json& j) const;
  nlohmann::json kind_json() const { return {{"kind", std::string(enum_name(kind_))}}; }

  double v_ = 0.0;

 private:
  CriticKind kind_;
  int n_inputs_;
};

// V == 0: the "critic off" ablation; the actor then receives r(t) itself as r_int.
class NullCritic final : public Critic {
 public:
  explicit NullCritic(int n_inputs) : Critic(CriticKind::None, n_inputs) {}
  double step(std::span<const double> x, double reward) override;
  void terminate(double /*reward*/) override {}
  void truncate() override {}
  double predict(std::span<const double> /*x*/) const override { return 0.0; }
  void set_step_sizes(double /*hidden_step*/, double /*output_step*/) override {}
  bool finite() const override { return true; }
  nlohmann::json to_json() const override { return kind_json(); }
  void from_json(const nlohmann::json& j) override { require_kind(j); }
};

// Weights are initialised from `rng`. Throws cac::UsageError on bad params or n_inputs < 1.
std::unique_ptr<Critic> make_critic(CriticKind kind, const CascadeCriticParams& params,
                                    int n_inputs, Rng& rng);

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

}  // namespace cac::core

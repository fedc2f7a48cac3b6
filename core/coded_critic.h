// A critic that reads a local code of its own (issue 31, candidate (i)): a fixed normalized
// Gaussian grid of the observation, independent of the actor's input, in front of an inner
// critic (linear or cascade) that learns by its usual local rule. So V can tell apart states
// that the raw observation's few global weights cannot.
#pragma once

#include <array>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/enum_names.h"
#include "base/rng.h"
#include "core/critic.h"
#include "core/rbf_code.h"

namespace cac::core {

struct CascadeCriticParams;

// How the grid covers the observation's axes.
enum class CriticCodeLayout {
  Full,   // one product grid over every axis: centres^d units
  Pairs,  // a product grid per pair of consecutive axes (0,1), (2,3), ...: the cart-pole's
          // (x, x_dot) and (theta, theta_dot); a last odd axis gets a grid of its own
};
constexpr auto enum_names(CriticCodeLayout) {
  return std::array{EnumName{CriticCodeLayout::Full, "full"},
                    EnumName{CriticCodeLayout::Pairs, "pairs"}};
}
constexpr std::string_view enum_noun(CriticCodeLayout) { return "critic code layout"; }

struct CodedCriticParams {
  CriticKind inner = CriticKind::Linear;  // the critic on the code: linear or cascade
  CriticCodeLayout layout = CriticCodeLayout::Pairs;
  int centres = 9;         // Gaussian centres per axis, evenly over +-range [count >= 2]
  double range = 2.0;      // [observation units] outer centres; each width is the spacing
  double step_gain = 1.0;  // the inner critic's steps times this [1]: a normalized code has
                           // |f|^2 well below the raw observation's, so it needs larger steps

  // Throws cac::UsageError naming prefix + the bad key.
  void validate(std::string_view prefix = "") const;

  template <class V>
  void visit(V& v) {
    v("inner", inner, "critic_kind=coded: the critic on the code: linear | cascade");
    v("layout", layout,
      "critic_kind=coded: full (one grid over all axes) | pairs (a grid per pair of axes)");
    v("centres", centres, "critic_kind=coded: centres per axis over +-range [count >= 2]");
    v("range", range,
      "critic_kind=coded: outer centres at +-range, width = spacing [observation units]");
    v("step_gain", step_gain, "critic_kind=coded: the inner critic's steps times this [1]");
  }
};

// The most units the code may have (a grid over a large observation is not what it is for).
inline constexpr int kMaxCriticCodeUnits = 16384;

class CodedCritic final : public Critic {
 public:
  // `inner` are the effective critic params (gamma, steps, lambda, ...) of the inner critic,
  // whose steps are multiplied by code.step_gain. Throws cac::UsageError on bad params.
  CodedCritic(const CodedCriticParams& code, const CascadeCriticParams& inner, int n_inputs,
              Rng& rng);

  double step(std::span<const double> x, double reward) override;
  void terminate(double reward) override {
    inner_->terminate(reward);
    v_ = 0.0;
  }
  void truncate() override { inner_->truncate(); }
  double predict(std::span<const double> x) const override;
  void set_step_sizes(double hidden_step, double output_step) override {
    inner_->set_step_sizes(hidden_step, output_step);
  }
  bool finite() const override { return inner_->finite(); }
  nlohmann::json to_json() const override;
  void from_json(const nlohmann::json& j) override;

  int code_units() const { return static_cast<int>(code_.size()); }
  // The code of x (size code_units()): every grid's normalized activations, concatenated.
  void encode(std::span<const double> x, std::span<double> out) const;
  const Critic& inner() const { return *inner_; }

 private:
  std::vector<RbfCode> grids_;                       // one per axis group
  mutable std::vector<std::vector<double>> inputs_;  // each grid's axes' values (scratch)
  std::vector<std::vector<int>> axes_;               // each grid's observation axes
  std::unique_ptr<Critic> inner_;
  mutable std::vector<double> code_;  // scratch of the code
};

// The coded critic of these params, for CriticSignal's factory.
std::unique_ptr<Critic> make_coded_critic(const CodedCriticParams& code,
                                          const CascadeCriticParams& inner, int n_inputs, Rng& rng);

}  // namespace cac::core

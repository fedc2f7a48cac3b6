// The critic "coded" (issue 31, candidate (i)): a fixed normalized Gaussian grid code of the
// observation, its own and independent of the actor's input, read by an inner critic (linear
// or cascade) that learns by its usual local rule, so that V can tell apart states the raw
// observation's few global weights cannot.
#pragma once

#include <array>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "cac/base/enum_names.h"
#include "cac/base/params_box.h"
#include "cac/base/rng.h"
#include "cac/core/critic.h"
#include "cac/core/rbf_code.h"

namespace cac::core {

// How the grid covers the observation's axes.
enum class CodeLayout {
  Full,   // one product grid over every axis: centres^d units
  Pairs,  // a product grid per pair of consecutive axes (0,1), (2,3), ...: the cart-pole's
          // (x, x_dot) and (theta, theta_dot); a last odd axis gets a grid of its own
};
constexpr auto enum_names(CodeLayout) {
  return std::array{EnumName{CodeLayout::Full, "full"}, EnumName{CodeLayout::Pairs, "pairs"}};
}
constexpr std::string_view enum_noun(CodeLayout) { return "critic code layout"; }

// The most units the code may have (a grid over a large observation is not what it is for).
inline constexpr int kMaxCriticCodeUnits = 16384;

struct CodedCriticParams {
  CodedCriticParams();  // the linear critic inside

  CodeLayout layout = CodeLayout::Pairs;
  int centres = 9;         // Gaussian centres per axis, evenly over +-range [count >= 2]
  double range = 2.0;      // [observation units] outer centres; each width is the spacing
  double step_gain = 1.0;  // the inner critic's steps times this [1]: a normalized code has
                           // |f|^2 well below the raw observation's, so it needs larger steps
  Choice inner;            // linear or cascade, its keys beside these

  // Throws cac::UsageError naming prefix + the bad key.
  void validate(std::string_view prefix = "") const;

  template <class V>
  void visit(V& v) {
    v("layout", layout, "full (one grid over all axes) | pairs (a grid per pair of axes)");
    v("centres", centres, "Gaussian centres per axis over +-range [count >= 2]");
    v("range", range, "outer centres at +-range, width = spacing [observation units]");
    v("step_gain", step_gain, "the inner critic's steps times this [1]");
    v.choice_inline("inner", inner, "the critic that reads the code (linear | cascade)");
  }
};

class CodedCritic final : public Critic {
 public:
  // The inner critic on the code at setup's discount and clock, its steps times step_gain.
  // Throws cac::UsageError naming the key ("centres: ...").
  CodedCritic(const CodedCriticParams& p, const CriticSetup& setup, Rng& rng);
  CodedCritic(const CodedCritic& other);
  CodedCritic& operator=(const CodedCritic&) = delete;
  ~CodedCritic() override;

  double step(std::span<const double> x, double reward) override;
  void terminate(double reward) override;
  void truncate() override;
  double predict(std::span<const double> x) const override;
  void set_step_sizes(double hidden_step, double output_step) override;
  bool finite() const override;
  std::unique_ptr<Critic> clone() const override;
  nlohmann::json to_json() const override;
  void from_json(const nlohmann::json& j) override;
  nlohmann::json constants() const override;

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

}  // namespace cac::core

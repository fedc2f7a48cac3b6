// The critic "none": V == 0, the "critic off" ablation; the actor then receives the reward
// itself as its TD error, in the units reward_units says.
#include <memory>
#include <string_view>

#include <nlohmann/json.hpp>

#include "cac/base/params.h"
#include "cac/core/critic.h"
#include "cac/core/critics/part.h"

namespace cac::core {

namespace {

struct NullCriticParams {
  // The unit of the TD error it passes on: true = r itself, false = (1 - gamma) r.
  bool reward_units = false;

  void validate(std::string_view /*prefix*/) const {}
  template <class V>
  void visit(V& v) {
    v("reward_units", reward_units, "the TD error is r itself (else (1-gamma) r) [bool]");
  }
};

class NullCritic final : public Critic {
 public:
  NullCritic(const NullCriticParams& p, const CriticSetup& setup)
      : Critic("none", setup, p.reward_units) {}
  double step(std::span<const double> x, double /*reward*/) override {
    check_inputs(x);
    return 0.0;
  }
  void terminate(double /*reward*/) override {}
  void truncate() override {}
  double predict(std::span<const double> /*x*/) const override { return 0.0; }
  void set_step_sizes(double /*hidden_step*/, double /*output_step*/) override {}
  bool finite() const override { return true; }
  std::unique_ptr<Critic> clone() const override { return std::make_unique<NullCritic>(*this); }
  nlohmann::json to_json() const override { return {{"kind", std::string(kind())}}; }
  void from_json(const nlohmann::json& j) override { require_kind(j); }
  nlohmann::json constants() const override {
    return {{"gamma", gamma()}, {"reward_units", reward_units()}};
  }
};

}  // namespace

CriticPart null_critic_part() {
  return critic_part<NullCritic, NullCriticParams>(
      "none", "no critic: V = 0, the actor learns from the reward itself (ablation)");
}

}  // namespace cac::core

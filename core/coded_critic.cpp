// The coded critic: a fixed Gaussian grid code of the observation read by an inner critic.
#include "core/coded_critic.h"

#include <cmath>
#include <string>
#include <utility>

#include "base/error.h"
#include "base/number.h"
#include "core/cascade_critic.h"
#include "core/json_eigen.h"

namespace cac::core {

namespace {

// The axis groups of a layout over n axes.
std::vector<std::vector<int>> axis_groups(CriticCodeLayout layout, int n) {
  std::vector<std::vector<int>> groups;
  if (layout == CriticCodeLayout::Full) {
    groups.emplace_back();
    for (int d = 0; d < n; ++d) groups.back().push_back(d);
    return groups;
  }
  for (int d = 0; d < n; d += 2) {
    groups.push_back(d + 1 < n ? std::vector<int>{d, d + 1} : std::vector<int>{d});
  }
  return groups;
}

// The grid over +-range on each of the group's axes: centre n-1-k is exactly -centre k (the
// actor code's layout, core/actor_code.cpp).
RbfCode group_grid(const CodedCriticParams& p, const std::vector<int>& axes) {
  const double spacing = 2.0 * p.range / (p.centres - 1);
  const double mid = 0.5 * (p.centres - 1);
  std::vector<RbfAxis> out;
  for (int d : axes) {
    RbfAxis a{"critic_code axis " + std::to_string(d), {}, spacing, 0.0};
    for (int k = 0; k < p.centres; ++k) a.centers.push_back((k - mid) * spacing);
    out.push_back(std::move(a));
  }
  return RbfCode(std::move(out));
}

CascadeCriticParams scaled_steps(CascadeCriticParams p, double gain) {
  p.hidden_step *= gain;
  p.output_step *= gain;
  return p;
}

}  // namespace

void CodedCriticParams::validate(std::string_view prefix) const {
  const std::string pre(prefix);
  if (inner != CriticKind::Linear && inner != CriticKind::Cascade) {
    throw UsageError(pre + "inner: must be linear or cascade, got " +
                     std::string(enum_name(inner)));
  }
  if (centres < 2) {
    throw UsageError(pre + "centres: must be an integer >= 2, got " + std::to_string(centres));
  }
  if (!(std::isfinite(range) && range > 0.0)) {
    throw UsageError(pre + "range: must be finite and > 0, got " + format_double(range));
  }
  if (!(std::isfinite(step_gain) && step_gain >= 0.0)) {
    throw UsageError(pre + "step_gain: must be finite and >= 0, got " + format_double(step_gain));
  }
}

CodedCritic::CodedCritic(const CodedCriticParams& code, const CascadeCriticParams& inner,
                         int n_inputs, Rng& rng)
    : Critic(CriticKind::Coded, n_inputs) {
  code.validate("critic_code.");
  long long units = 0;
  for (auto& group : axis_groups(code.layout, n_inputs)) {
    long long n = 1;
    for (std::size_t i = 0; i < group.size(); ++i) n *= code.centres;
    units += n;
    if (units > kMaxCriticCodeUnits) {
      throw UsageError("critic_code.centres: " + std::to_string(code.centres) +
                       " per axis gives more than " + std::to_string(kMaxCriticCodeUnits) +
                       " units");
    }
    grids_.push_back(group_grid(code, group));
    inputs_.emplace_back(group.size(), 0.0);
    axes_.push_back(std::move(group));
  }
  code_.assign(static_cast<std::size_t>(units), 0.0);
  inner_ =
      make_critic(code.inner, scaled_steps(inner, code.step_gain), static_cast<int>(units), rng);
}

void CodedCritic::encode(std::span<const double> x, std::span<double> out) const {
  check_inputs(x);
  std::size_t at = 0;
  for (std::size_t g = 0; g < grids_.size(); ++g) {
    auto& in = inputs_[g];
    for (std::size_t i = 0; i < in.size(); ++i) in[i] = x[static_cast<std::size_t>(axes_[g][i])];
    const auto n = static_cast<std::size_t>(grids_[g].units());
    grids_[g].encode(in, out.subspan(at, n));
    at += n;
  }
}

double CodedCritic::step(std::span<const double> x, double reward) {
  encode(x, code_);
  v_ = inner_->step(code_, reward);
  return v_;
}

double CodedCritic::predict(std::span<const double> x) const {
  std::vector<double> code(code_.size());
  encode(x, code);
  return inner_->predict(code);
}

nlohmann::json CodedCritic::to_json() const {
  nlohmann::json j = kind_json();
  j["n_inputs"] = input_dim();
  j["code_units"] = code_units();
  j["inner"] = inner_->to_json();
  j["value"] = v_;
  return j;
}

void CodedCritic::from_json(const nlohmann::json& j) {
  require_kind(j);
  if (!j.contains("inner")) throw UsageError("coded critic: missing 'inner'");
  const double v = j.contains("value") ? number_from_json(j, "value") : 0.0;
  try {
    inner_->from_json(j["inner"]);
  } catch (const UsageError& e) {
    throw UsageError(std::string("inner: ") + e.what());
  }
  v_ = v;
}

std::unique_ptr<Critic> make_coded_critic(const CodedCriticParams& code,
                                          const CascadeCriticParams& inner, int n_inputs,
                                          Rng& rng) {
  return std::make_unique<CodedCritic>(code, inner, n_inputs, rng);
}

}  // namespace cac::core

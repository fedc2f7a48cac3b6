// The coded critic: a fixed Gaussian grid code of the observation read by an inner critic.
#include "cac/core/critics/coded_critic.h"

#include <cmath>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "cac/base/error.h"
#include "cac/base/number.h"
#include "cac/base/params.h"
#include "cac/core/critics/part.h"
#include "cac/core/json_eigen.h"

namespace cac::core {

namespace {

// The axis groups of a layout over n axes.
std::vector<std::vector<int>> axis_groups(CodeLayout layout, int n) {
  std::vector<std::vector<int>> groups;
  if (layout == CodeLayout::Full) {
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
// actor code's layout, core/codes/grid_code.cpp).
RbfCode group_grid(const CodedCriticParams& p, const std::vector<int>& axes) {
  const double spacing = 2.0 * p.range / (p.centres - 1);
  const double mid = 0.5 * (p.centres - 1);
  std::vector<RbfAxis> out;
  for (int d : axes) {
    RbfAxis a{"critic code axis " + std::to_string(d), {}, spacing, 0.0};
    for (int k = 0; k < p.centres; ++k) a.centers.push_back((k - mid) * spacing);
    out.push_back(std::move(a));
  }
  return RbfCode(std::move(out));
}

// The inner critic's unit of V, read before it is made (the base class needs it first).
bool inner_reward_units(const CodedCriticParams& p) {
  nlohmann::json j = nlohmann::json::object();
  p.inner.params().to_json(j);
  return j.value("reward_units", false);
}

const CodedCriticParams& validated(const CodedCriticParams& p) {
  p.validate();
  return p;
}

}  // namespace

CodedCriticParams::CodedCriticParams() : inner(critic_parts(), "linear") {}

void CodedCriticParams::validate(std::string_view prefix) const {
  require_param(inner.name() == "linear" || inner.name() == "cascade", prefix, "inner",
                "must be linear or cascade, got " + std::string(inner.name()));
  require_param(centres >= 2, prefix, "centres",
                "must be an integer >= 2, got " + std::to_string(centres));
  require_param(std::isfinite(range) && range > 0.0, prefix, "range",
                "must be finite and > 0, got " + format_double(range));
  require_param(std::isfinite(step_gain) && step_gain >= 0.0, prefix, "step_gain",
                "must be finite and >= 0, got " + format_double(step_gain));
  inner.params().validate(prefix);
}

CodedCritic::CodedCritic(const CodedCriticParams& p, const CriticSetup& setup, Rng& rng)
    : Critic("coded", setup, inner_reward_units(validated(p))) {
  long long units = 0;
  for (auto& group : axis_groups(p.layout, setup.n_inputs)) {
    long long n = 1;
    for (std::size_t i = 0; i < group.size() && n <= kMaxCriticCodeUnits; ++i) n *= p.centres;
    units += n;
    if (units > kMaxCriticCodeUnits) {
      throw UsageError("centres: " + std::to_string(p.centres) + " per axis gives more than " +
                       std::to_string(kMaxCriticCodeUnits) + " units");
    }
    grids_.push_back(group_grid(p, group));
    inputs_.emplace_back(group.size(), 0.0);
    axes_.push_back(std::move(group));
  }
  code_.assign(static_cast<std::size_t>(units), 0.0);
  CriticSetup inner = setup;
  inner.n_inputs = static_cast<int>(units);
  inner.step_gain = setup.step_gain * p.step_gain;
  inner_ = make_critic(p.inner, inner, rng);
}

CodedCritic::CodedCritic(const CodedCritic& other)
    : Critic(other),
      grids_(other.grids_),
      inputs_(other.inputs_),
      axes_(other.axes_),
      inner_(other.inner_->clone()),
      code_(other.code_) {}

CodedCritic::~CodedCritic() = default;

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

void CodedCritic::terminate(double reward) {
  inner_->terminate(reward);
  v_ = 0.0;
}

void CodedCritic::truncate() { inner_->truncate(); }

double CodedCritic::predict(std::span<const double> x) const {
  std::vector<double> code(code_.size());
  encode(x, code);
  return inner_->predict(code);
}

void CodedCritic::set_step_sizes(double hidden_step, double output_step) {
  inner_->set_step_sizes(hidden_step, output_step);
}

bool CodedCritic::finite() const { return inner_->finite() && std::isfinite(v_); }

std::unique_ptr<Critic> CodedCritic::clone() const { return std::make_unique<CodedCritic>(*this); }

nlohmann::json CodedCritic::constants() const {
  return {{"gamma", gamma()}, {"code_units", code_units()}, {"inner", inner_->constants()}};
}

nlohmann::json CodedCritic::to_json() const {
  nlohmann::json j = kind_json();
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

CriticPart coded_critic_part() {
  return critic_part<CodedCritic, CodedCriticParams>(
      "coded", "an inner linear or cascade critic on a Gaussian grid code of its own");
}

}  // namespace cac::core

// The cac algorithm's mixed actor signal (issue 31, candidates (iii) and (iv)): the TD errors
// of two critics of different horizons (a fast one for the catch, a slow one for the drift)
// and the reward minus an EWMA baseline, in one r_int:
//   r_int = (1 - m) [(1 - w) delta_fast + w delta_slow] + m (r - b).
// Each term is in reward units and each alone drives the actor with an expected weight change
// per second that does not depend on dt (docs/learner.md §3.1); the actor's update is linear in
// r_int, so a mix with weights fixed in [0, 1] keeps that: m and w mean the same at every dt.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "cac/core/algos/cac.h"
#include "cac/core/algos/pg.h"

namespace cac::core {

// The signal of p.mix (enabled): the fast critic is p's own (its weights from
// derive_seed(seed, "critic"), as CriticSignal's), the slow one p's critic at
// slow_tau_c/slow_lambda with weights from derive_seed(seed, "critic.slow").
class MixSignal final : public ActorSignal {
 public:
  MixSignal(const CacParams& p, double dt, int obs_dim, std::uint64_t seed);

  void begin_episode() override;
  double step(std::span<const double> obs, double reward, bool first) override;
  double end_episode(std::span<const double> obs, double reward, EpisodeEnd end,
                     bool first) override;
  double value() const override { return fast_.value(); }  // the fast critic's V(t)
  bool finite() const override;
  void save(nlohmann::json& agent) const override;
  std::string_view required_state() const override { return "critic"; }
  void restore(const nlohmann::json& state) override;
  void restore_episode(const nlohmann::json& episode) override;

  const CriticSignal& fast() const { return fast_; }
  const CriticSignal* slow() const { return slow_ ? &*slow_ : nullptr; }
  const BaselineSignal& baseline() const { return baseline_; }
  // The seed the slow critic's CriticSignal is made with, for tests.
  static std::uint64_t slow_seed(std::uint64_t seed);
  // p with the slow critic's horizon and lambda.
  static CacParams slow_params(const CacParams& p);

 private:
  double mix(double fast, double slow, double baseline) const;

  SignalMixParams p_;
  CriticSignal fast_;
  std::optional<CriticSignal> slow_;
  BaselineSignal baseline_;
};

}  // namespace cac::core

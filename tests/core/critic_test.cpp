// Tests of the critic interface on every registered critic (core/critics/registry.h): the
// protocol, save/restore and copies, the shape and discount checks, and the TD error. The list
// comes from the registry, so a new critic is held to the same contract.
#include "cac/core/critic.h"

#include <cctype>
#include <cmath>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cac/base/error.h"
#include "cac/base/params.h"
#include "cac/core/critics/registry.h"

namespace cac::core {
namespace {

constexpr double kGamma = 0.9;

std::unique_ptr<Critic> make(std::string_view kind, int n_inputs, std::uint64_t seed = 1) {
  const Choice c(critic_parts(), kind);
  Rng rng(seed);
  return make_critic(c, CriticSetup{n_inputs, kGamma, 0.0}, rng);
}

class EveryCritic : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryCritic, KeepsTheProtocolAndItsOwnState) {
  const std::string kind = GetParam();
  auto c = make(kind, 3);
  EXPECT_EQ(c->kind(), kind);
  EXPECT_EQ(c->input_dim(), 3);
  EXPECT_EQ(c->gamma(), kGamma);
  const double x[3] = {1.0, 0.5, -0.25};
  for (int t = 0; t < 6; ++t) c->step(x, t == 3 ? 1.0 : 0.0);
  EXPECT_TRUE(c->finite());
  EXPECT_EQ(c->predict(x), c->predict(x));  // changes nothing
  // A saved state names its kind; a critic of another kind refuses it.
  const nlohmann::json saved = nlohmann::json::parse(c->to_json().dump());
  EXPECT_EQ(saved["kind"], kind);
  for (const auto& other : critic_parts().parts()) {
    if (other.name == kind) continue;
    try {
      make(other.name, 3)->from_json(saved);
      ADD_FAILURE() << other.name << " took a " << kind << " state";
    } catch (const UsageError& e) {
      EXPECT_EQ(std::string(e.what()), "critic: expected kind '" + std::string(other.name) + "'");
    }
  }
  // A restored critic and a clone continue exactly as the original.
  auto restored = make(kind, 3, 99);
  restored->from_json(saved);
  const auto twin = c->clone();
  for (int t = 0; t < 5; ++t) {
    const double v = c->step(x, 0.5);
    EXPECT_EQ(restored->step(x, 0.5), v) << t;
    EXPECT_EQ(twin->step(x, 0.5), v) << t;
  }
  c->terminate(-1.0);
  EXPECT_EQ(c->value(), 0.0);
  EXPECT_EQ(twin->step(x, 0.5), restored->step(x, 0.5)) << "the clone saw the original's end";
  // The TD error is the coupling's, in the critic's units.
  EXPECT_EQ(c->td_error(1.0, 0.5, 0.25),
            intrinsic_reward(kGamma, c->reward_units(), 1.0, 0.5, 0.25));
  EXPECT_TRUE(c->constants().contains("gamma"));
}

TEST_P(EveryCritic, RefusesNoInputsAndADiscountOutsideTheOpenUnitInterval) {
  EXPECT_THROW(make(GetParam(), 0), UsageError);
  const Choice c(critic_parts(), GetParam());
  Rng rng(1);
  for (double gamma : {0.0, 1.0, std::nan("")}) {
    EXPECT_THROW(make_critic(c, CriticSetup{2, gamma, 0.0}, rng), UsageError) << gamma;
  }
  auto ok = make(GetParam(), 2);
  const double x[3] = {0.0, 0.0, 0.0};
  EXPECT_THROW(ok->step(x, 0.0), RuntimeFailure);
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryCritic, ::testing::ValuesIn(critic_parts().names()),
                         [](const auto& param_info) {
                           std::string s = param_info.param;
                           for (char& ch : s)
                             ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                           return s;
                         });

TEST(Critic, NoneIsZero) {
  auto c = make("none", 2);
  const double x[2] = {5, 6};
  EXPECT_EQ(c->step(x, 3.0), 0.0);
  c->terminate(-1.0);
  EXPECT_EQ(c->value(), 0.0);
  EXPECT_EQ(c->predict(x), 0.0);
}

// Keys of one name are one key: the registered critics that share a key give it one type, so
// switching critics carries its value (base/params.h) instead of failing on it.
TEST(Critic, SharedKeysHaveOneType) {
  std::map<std::string, nlohmann::json::value_t> seen;
  for (const auto& part : critic_parts().parts()) {
    nlohmann::json j = nlohmann::json::object();
    part.params()->to_json(j);
    for (auto it = j.begin(); it != j.end(); ++it) {
      auto t = it->type();
      if (t == nlohmann::json::value_t::number_integer ||
          t == nlohmann::json::value_t::number_unsigned)
        t = nlohmann::json::value_t::number_integer;
      const auto [pos, fresh] = seen.emplace(it.key(), t);
      EXPECT_TRUE(fresh || pos->second == t) << it.key() << " in " << part.name;
    }
  }
}

TEST(Critic, IntrinsicRewardInBothUnits) {
  // Reference code: 0.02*reward + 0.98*V(t) - V(t-1).
  EXPECT_DOUBLE_EQ(intrinsic_reward(0.98, false, 1.0, 0.5, 0.25), 0.02 + 0.98 * 0.5 - 0.25);
  EXPECT_DOUBLE_EQ(intrinsic_reward(0.98, true, 1.0, 0.5, 0.25), 1.0 + 0.98 * 0.5 - 0.25);
  // After a terminal step V = 0: the TD error is the scaled reward minus V(T-1), exactly.
  EXPECT_EQ(intrinsic_reward(0.9, false, 2.0, 0.0, 0.125), (1.0 - 0.9) * 2.0 - 0.125);
}

}  // namespace
}  // namespace cac::core

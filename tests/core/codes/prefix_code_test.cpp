// Tests of the actor code prefix: the observation's first inputs copied exactly, and refused
// parameters and shapes.
#include "cac/core/codes/prefix_code.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cac/base/error.h"
#include "cac/base/params.h"
#include "cac/base/rng.h"
#include "cac/core/codes/registry.h"

namespace cac::core {
namespace {

std::unique_ptr<ActorCode> prefix(int inputs, int obs_dim) {
  Choice c(actor_code_parts(), "prefix");
  c.as<PrefixCodeParams>().inputs = inputs;
  return make_actor_code(c, obs_dim);
}

// prefix copies the first `inputs` observation values bit for bit and ignores the rest; no grid
// is built (a grid over 771 inputs would be refused).
TEST(PrefixCode, IsTheObservationsFirstInputsExactly) {
  Rng rng(3);
  for (int k : {1, 3, 5}) {
    const auto c = prefix(k, 5);
    EXPECT_EQ(c->dim(), k);
    std::vector<double> x(5), out(static_cast<std::size_t>(k));
    for (double& v : x) v = rng.uniform(-4.0, 4.0);
    c->encode(x, out);
    for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i], x[i]) << k << " " << i;
    x[4] = 1e300;  // a value beyond the prefix changes nothing
    std::vector<double> again(out.size());
    if (k < 5) {
      c->encode(x, again);
      EXPECT_EQ(again, out);
    }
  }
  EXPECT_EQ(prefix(700, 771)->dim(), 700);
}

TEST(PrefixCode, BadParametersAndShapesAreRefused) {
  for (const auto& [inputs, obs] : {std::pair{0, 4}, std::pair{-1, 4}, std::pair{5, 4}}) {
    try {
      (void)prefix(inputs, obs);
      ADD_FAILURE() << inputs;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("actor_code.inputs"), std::string::npos) << e.what();
    }
  }
  const auto p = prefix(1, 2);
  std::vector<double> one(1), three(3);
  EXPECT_THROW(p->encode(std::array{0.0}, one), std::invalid_argument);         // input size
  EXPECT_THROW(p->encode(std::array{0.0, 0.0}, three), std::invalid_argument);  // output size
  EXPECT_THROW(p->encode(std::array{std::nan(""), 0.0}, one), std::invalid_argument);
}

}  // namespace
}  // namespace cac::core

// Tests of the Eigen <-> JSON helpers: exact round trip, shape and type errors named.
#include "cac/core/json_eigen.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "cac/base/error.h"

namespace cac::core {
namespace {

TEST(JsonEigen, RoundTripIsExact) {
  Eigen::VectorXd v(3);
  v << 0.1, -1.0 / 3.0, 1e-300;
  RowMatrix m(2, 3);
  m << 1, 2, 3, 4, 5, std::nextafter(6.0, 7.0);
  const nlohmann::json j = nlohmann::json::parse(
      nlohmann::json{{"v", vector_to_json(v)}, {"m", matrix_to_json(m)}}.dump());
  Eigen::VectorXd v2 = Eigen::VectorXd::Zero(3);
  RowMatrix m2 = RowMatrix::Zero(2, 3);
  vector_from_json(j, "v", v2);
  matrix_from_json(j, "m", m2);
  EXPECT_EQ(v2, v);
  EXPECT_EQ(m2, m);
  EXPECT_EQ(j["m"]["data"][1], 2.0);  // row-major
}

std::string error_of(const nlohmann::json& j, Eigen::Index rows, Eigen::Index cols) {
  RowMatrix m = RowMatrix::Zero(rows, cols);
  try {
    matrix_from_json(j, "w", m);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonEigen, ShapeAndTypeErrorsNameTheField) {
  RowMatrix m(2, 2);
  m << 1, 2, 3, 4;
  const nlohmann::json j = {{"w", matrix_to_json(m)}};
  EXPECT_EQ(error_of(j, 2, 2), "");
  EXPECT_NE(error_of(j, 3, 2).find("wrong shape"), std::string::npos);
  EXPECT_NE(error_of(nlohmann::json{{"x", 1}}, 2, 2).find("missing field 'w'"), std::string::npos);
  nlohmann::json bad = j;
  bad["w"]["data"][0] = "one";
  EXPECT_NE(error_of(bad, 2, 2).find("non-number"), std::string::npos);
  bad = j;
  bad["w"]["data"].erase(0);
  EXPECT_NE(error_of(bad, 2, 2).find("wrong shape"), std::string::npos);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(vector_from_json(nlohmann::json{{"v", {1.0}}}, "v", v), UsageError);
  EXPECT_THROW(number_from_json(nlohmann::json{{"n", "x"}}, "n"), UsageError);
  EXPECT_THROW(number_from_json(nlohmann::json{{"n", nullptr}}, "n"), UsageError);
}

}  // namespace
}  // namespace cac::core

// JSON encoding of Eigen weight vectors and matrices for save/load, with shape checks that
// throw cac::UsageError describing the problem (the caller adds the file name).
#pragma once

#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "cac/base/rng.h"

namespace cac::core {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// A vector as a JSON array of numbers (doubles are written with round-trip precision).
nlohmann::json vector_to_json(const Eigen::VectorXd& v);
// A matrix as {"rows": r, "cols": c, "data": [row-major values]}.
nlohmann::json matrix_to_json(const RowMatrix& m);

// Reads `what` (a field name used in messages) into `out`, which must already have the
// expected size; throws UsageError "<what>: ..." on a missing field, wrong type or shape.
void vector_from_json(const nlohmann::json& parent, const std::string& what, Eigen::VectorXd& out);
void matrix_from_json(const nlohmann::json& parent, const std::string& what, RowMatrix& out);
// A finite number field.
double number_from_json(const nlohmann::json& parent, const std::string& what);

// A generator's complete state (words as decimal strings: exact); rng_from_json throws
// UsageError "field '<what>' is malformed" naming the field.
nlohmann::json rng_to_json(const Rng& rng);
RngState rng_from_json(const nlohmann::json& j, const std::string& what);

}  // namespace cac::core

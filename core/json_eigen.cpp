// Eigen <-> JSON with strict shape and type checks for learner save/load.
#include "cac/core/json_eigen.h"

#include "cac/base/error.h"
#include "cac/base/json_input.h"

namespace cac::core {

namespace {

const nlohmann::json& field(const nlohmann::json& parent, const std::string& what) {
  if (!parent.is_object()) throw UsageError(what + ": parent is not a JSON object");
  auto it = parent.find(what);
  if (it == parent.end()) throw UsageError("missing field '" + what + "'");
  return *it;
}

void read_numbers(const nlohmann::json& arr, const std::string& what, double* out, Eigen::Index n) {
  if (!arr.is_array()) throw UsageError("field '" + what + "' is not an array");
  if (static_cast<Eigen::Index>(arr.size()) != n) {
    throw UsageError("field '" + what + "' has " + std::to_string(arr.size()) +
                     " values, expected " + std::to_string(n) + " (wrong shape)");
  }
  const std::string where = "field '" + what + "'";
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& e = arr[static_cast<std::size_t>(i)];
    if (!e.is_number()) throw UsageError(where + " holds a non-number: " + e.dump());
    out[i] = json_to<double>(e, where);
  }
}

}  // namespace

nlohmann::json vector_to_json(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

nlohmann::json matrix_to_json(const RowMatrix& m) {
  nlohmann::json data = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.size(); ++i) data.push_back(m.data()[i]);
  return {{"rows", m.rows()}, {"cols", m.cols()}, {"data", std::move(data)}};
}

void vector_from_json(const nlohmann::json& parent, const std::string& what, Eigen::VectorXd& out) {
  read_numbers(field(parent, what), what, out.data(), out.size());
}

void matrix_from_json(const nlohmann::json& parent, const std::string& what, RowMatrix& out) {
  const auto& m = field(parent, what);
  if (!m.is_object() || !m.contains("rows") || !m.contains("cols") || !m.contains("data") ||
      !m["rows"].is_number_integer() || !m["cols"].is_number_integer()) {
    throw UsageError("field '" + what + "' is not a {rows, cols, data} matrix");
  }
  const auto rows = json_to<std::int64_t>(m["rows"], "field '" + what + "' rows");
  const auto cols = json_to<std::int64_t>(m["cols"], "field '" + what + "' cols");
  if (rows != out.rows() || cols != out.cols()) {
    throw UsageError("field '" + what + "' is " + std::to_string(rows) + "x" +
                     std::to_string(cols) + ", expected " + std::to_string(out.rows()) + "x" +
                     std::to_string(out.cols()) + " (wrong shape)");
  }
  read_numbers(m["data"], what, out.data(), out.size());
}

double number_from_json(const nlohmann::json& parent, const std::string& what) {
  const auto& f = field(parent, what);
  if (!f.is_number()) throw UsageError("field '" + what + "' is not a number: " + f.dump());
  return json_to<double>(f, "field '" + what + "'");
}

nlohmann::json rng_to_json(const Rng& rng) {
  const RngState s = rng.state();
  nlohmann::json words = nlohmann::json::array();
  for (std::uint64_t w : s.words) words.push_back(std::to_string(w));  // strings: exact
  return {{"words", words}, {"spare", s.spare}, {"has_spare", s.has_spare}};
}

RngState rng_from_json(const nlohmann::json& j, const std::string& what) {
  RngState s;
  if (!j.is_object() || !j.contains("words") || !j["words"].is_array() || j["words"].size() != 4 ||
      !j.contains("spare") || !j["spare"].is_number() || !j.contains("has_spare") ||
      !j["has_spare"].is_boolean()) {
    throw UsageError("field '" + what + "' is malformed");
  }
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& w = j["words"][i];
    if (!w.is_string()) throw UsageError("field '" + what + "' is malformed");
    try {
      std::size_t used = 0;
      s.words[i] = std::stoull(w.get<std::string>(), &used);
      if (used != w.get<std::string>().size()) throw UsageError("");
    } catch (const std::exception&) {
      throw UsageError("field '" + what + "' holds a bad word: " + w.dump());
    }
  }
  s.spare = json_to<double>(j["spare"], "field '" + what + "' spare");
  s.has_spare = j["has_spare"].get<bool>();
  return s;
}

}  // namespace cac::core

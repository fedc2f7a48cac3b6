// The reader of the versioned save format's envelope (the factory is core/algos/registry.cpp).
#include "cac/core/agent.h"

#include <limits>
#include <string>

#include "cac/base/error.h"
#include "cac/base/fileio.h"
#include "cac/base/json_input.h"
#include "cac/base/params.h"

namespace cac::core {

namespace {

// Read checked (base/json_input.h): a dimension of 2^32 + 1 must not wrap to 1.
int positive_int(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || !j[key].is_number_integer()) {
    throw UsageError(std::string("missing or bad '") + key + "' (expected an integer >= 1)");
  }
  return json_to<int>(j[key], std::string("key ") + key, 1, std::numeric_limits<int>::max());
}

}  // namespace

std::unique_ptr<Agent> agent_from_json(const nlohmann::json& j) {
  if (!j.is_object()) throw UsageError("not a saved agent (not a JSON object)");
  if (j.value("format", "") != kAgentFormat) {
    throw UsageError(std::string("not a saved agent (field 'format' is not '") + kAgentFormat +
                     "')");
  }
  if (!j.contains("format_version") || !j["format_version"].is_number_integer()) {
    throw UsageError("missing or bad 'format_version'");
  }
  const auto version = json_to<std::int64_t>(j["format_version"], "key format_version");
  if (version < kAgentFormatOldest || version > kAgentFormatVersion) {
    throw UsageError("unsupported format_version " + std::to_string(version) +
                     " (this build reads " + std::to_string(kAgentFormatOldest) + " to " +
                     std::to_string(kAgentFormatVersion) + ")");
  }
  if (!j.contains("algo") || !j["algo"].is_string()) throw UsageError("missing or bad 'algo'");
  const int obs_dim = positive_int(j, "obs_dim");
  const int action_dim = positive_int(j, "action_dim");
  if (!j.contains("dt") || !j["dt"].is_number()) throw UsageError("missing or bad 'dt'");
  const double dt = json_to<double>(j["dt"], "key dt");
  if (!j.contains("seed") || !j["seed"].is_number_unsigned())
    throw UsageError("missing or bad 'seed'");
  const auto seed = json_to<std::uint64_t>(j["seed"], "key seed");
  if (!j.contains("config")) throw UsageError("missing 'config'");
  AgentConfig cfg;
  // A version 1 file holds 0.2.0's flat configuration with every key: read as such.
  params_from_json(cfg, j["config"], version < kAgentFormatVersion ? Trust::Lenient : Trust::Auto);
  if (cfg.algo_name() != j["algo"].get<std::string>()) {
    throw UsageError("'algo' " + j["algo"].dump() + " disagrees with config.algo '" +
                     std::string(cfg.algo_name()) + "'");
  }
  auto agent = make_agent(cfg, dt, obs_dim, action_dim, seed);
  if (!j.contains("state")) throw UsageError("missing 'state'");
  agent->restore_state(j["state"]);
  return agent;
}

std::unique_ptr<Agent> load_agent(const std::filesystem::path& file) {
  const std::string text = read_file(file);  // UsageError naming the file
  nlohmann::json j;
  try {
    j = parse_json_input(text);
  } catch (const UsageError& e) {
    throw UsageError(file.string() + ": not valid JSON (corrupt or truncated file): " + e.what());
  }
  try {
    return agent_from_json(j);
  } catch (const UsageError& e) {
    throw UsageError(file.string() + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {
    throw UsageError(file.string() + ": malformed agent file: " + e.what());
  }
}

void save_agent(const Agent& agent, const std::filesystem::path& file) {
  write_file_atomic(file, agent.to_json().dump(1) + "\n");
}

}  // namespace cac::core

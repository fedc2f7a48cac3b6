// Strict CSV parsing of trajectories (every cell must be a finite number) and the episode
// writer (CsvTable). Hand-rolled reading: the format is a flat numeric table without quoting.
#include "cac/render/trajectory_csv.h"

#include <array>
#include <optional>
#include <string_view>

#include "cac/base/csv.h"
#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/fileio.h"
#include "cac/base/number.h"

namespace cac::render {

namespace {

// The cells of one line, each trimmed.
std::vector<std::string_view> cells_of(std::string_view line) {
  std::vector<std::string_view> cells = split(line, ',');
  for (auto& c : cells) c = trim(c);
  return cells;
}

constexpr std::array<const char*, 5> kRequired = {"t", "x", "x_dot", "theta", "theta_dot"};

}  // namespace

std::vector<FrameInfo> parse_trajectory_csv(const std::string& text, const std::string& name) {
  const std::vector<std::string_view> lines = split(text, '\n');
  if (trim(lines[0]).empty()) throw UsageError(name + ": empty trajectory file");

  const std::vector<std::string_view> header = cells_of(lines[0]);
  auto column = [&](std::string_view col) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == col) return i;
    }
    return std::nullopt;
  };
  std::array<std::size_t, kRequired.size()> idx{};
  for (std::size_t k = 0; k < kRequired.size(); ++k) {
    const auto c = column(kRequired[k]);
    if (!c) {
      throw UsageError(name + ": header has no '" + kRequired[k] +
                       "' column (needs t,x,x_dot,theta,theta_dot)");
    }
    idx[k] = *c;
  }
  const auto value_col = column("value");
  const auto action_col = column("action");

  std::vector<FrameInfo> out;
  for (std::size_t ln = 1; ln < lines.size(); ++ln) {
    if (trim(lines[ln]).empty()) continue;  // tolerate blank lines (e.g. a trailing one)
    const std::vector<std::string_view> cells = cells_of(lines[ln]);
    if (cells.size() != header.size()) {
      throw UsageError(name + ": line " + std::to_string(ln + 1) + " has " +
                       std::to_string(cells.size()) + " fields, header has " +
                       std::to_string(header.size()));
    }
    auto number = [&](std::size_t col) {
      const std::string_view cell = cells[col];
      double v = 0.0;
      if (!parse_number(cell, v)) {
        throw UsageError(name + ": line " + std::to_string(ln + 1) + ", column '" +
                         excerpt(header[col]) + "': '" + excerpt(cell) +
                         "' is not a finite number");
      }
      return v;
    };
    FrameInfo f;
    f.t = number(idx[0]);
    f.state.x = number(idx[1]);
    f.state.x_dot = number(idx[2]);
    f.state.theta = number(idx[3]);
    f.state.theta_dot = number(idx[4]);
    if (value_col) f.value = number(*value_col);
    if (action_col) f.action = number(*action_col);
    if (!out.empty() && !(f.t > out.back().t)) {
      throw UsageError(name + ": line " + std::to_string(ln + 1) +
                       ": t = " + excerpt(cells[idx[0]]) + " does not increase");
    }
    out.push_back(f);
  }
  if (out.empty()) throw UsageError(name + ": trajectory has a header but no rows");
  return out;
}

std::vector<FrameInfo> read_trajectory_csv(const std::filesystem::path& path) {
  return parse_trajectory_csv(read_file(path), path.string());
}

std::string format_episode_csv(const std::vector<FrameInfo>& frames) {
  CsvTable csv{"t", "x", "x_dot", "theta", "theta_dot", "action"};
  for (const FrameInfo& f : frames) {
    csv.add(f.t).add(f.state.x).add(f.state.x_dot).add(f.state.theta).add(f.state.theta_dot);
    csv.add(f.action);
    csv.end_row();
  }
  return csv.text();
}

}  // namespace cac::render

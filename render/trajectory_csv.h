// Trajectory files: reading a CSV such as `cac replay` writes (t,x,x_dot,theta,theta_dot and
// optionally value, action), and writing the per-frame episode.csv of `cac render`.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cac/render/frame_info.h"

namespace cac::render {

// Reads a CSV with a header naming at least t,x,x_dot,theta,theta_dot (any order; extra
// columns ignored; `value` and `action` used when present). Throws UsageError naming the file,
// and the line and column, for a missing file, a missing column or a malformed number.
std::vector<FrameInfo> read_trajectory_csv(const std::filesystem::path& path);
// The same from text already in memory; `name` is used in error messages.
std::vector<FrameInfo> parse_trajectory_csv(const std::string& text, const std::string& name);

// episode.csv: header `t,x,x_dot,theta,theta_dot,action`, one row per frame, numbers in
// shortest round-trip form.
std::string format_episode_csv(const std::vector<FrameInfo>& frames);

}  // namespace cac::render

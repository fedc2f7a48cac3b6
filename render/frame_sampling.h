// Frames at the video rate whatever the simulation step: the state at t_k = t_0 + k / fps is
// interpolated from a trajectory sampled at any (even irregular) dt.
#pragma once

#include <vector>

#include "cac/render/frame_info.h"

namespace cac::render {

// Returns frames at t_0 + k / fps for k = 0, 1, ... while t_k <= min(t_end, t_0 + seconds)
// (seconds <= 0: the whole trajectory). `samples` must be non-empty with strictly increasing t.
// State and value are interpolated linearly; the action is held (zero-order hold), as the
// simulator applies it over a whole step. Throws UsageError on bad samples or fps <= 0.
std::vector<FrameInfo> resample_to_fps(const std::vector<FrameInfo>& samples, double fps,
                                       double seconds = 0.0);

}  // namespace cac::render

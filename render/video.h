// H.264 MP4 from numbered PNG frames by running ffmpeg (posix_spawnp, no shell), writing the
// video whole (temp file + rename).
#pragma once

#include <filesystem>
#include <string>

namespace cac::render {

struct VideoOptions {
  std::string ffmpeg = "ffmpeg";  // program, looked up on PATH
  int crf = 20;                   // x264 quality: visually lossless for this flat-shaded scene
};

// Runs `ffmpeg -y -framerate FPS -i DIR/PATTERN -c:v libx264 -pix_fmt yuv420p -crf CRF
// -movflags +faststart OUT`. `pattern` is printf-style, e.g. "frame_%05d.png".
// Throws UsageError for fps <= 0, a missing first frame, or an odd frame width or height
// (yuv420p needs both even); RuntimeFailure if ffmpeg is missing or fails, with its last
// error line. The frames are never touched.
void encode_video(const std::filesystem::path& frames_dir, const std::string& pattern, double fps,
                  const std::filesystem::path& out_mp4, const VideoOptions& options = {});

// Width and height from a PNG's header (IHDR) without decoding it. Throws UsageError naming
// the path if it is missing or not a PNG.
std::pair<int, int> png_size(const std::filesystem::path& path);

}  // namespace cac::render

// PNG files of rendered frames: a fast writer (zlib level 1, no row filter: frames are
// throw-away inputs for the video encoder) and a reader used by tests and tools.
#pragma once

#include <filesystem>
#include <string>

#include "cac/render/image.h"

namespace cac::render {

// Encodes `image` as an 8-bit RGB PNG in memory. Throws RuntimeFailure on libpng error.
std::string encode_png(const Image& image);

// Writes `image` to `path` whole (temp file + rename). Throws RuntimeFailure naming the path.
void write_png(const std::filesystem::path& path, const Image& image);

// Reads any PNG libpng understands and converts it to 8-bit RGB (alpha dropped, gray and
// palette expanded). Throws UsageError naming the path if missing or not a valid PNG.
Image read_png(const std::filesystem::path& path);

}  // namespace cac::render

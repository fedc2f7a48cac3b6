// An 8-bit RGB image in memory, top row first: what the renderer produces and the PNG
// writer/reader consume. Plain data, no GL.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace cac::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3 bytes, row 0 = top of the picture

  static constexpr int kChannels = 3;

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * kChannels) {}

  std::size_t offset(int x, int y) const {
    return (static_cast<std::size_t>(y) * width + x) * kChannels;
  }
  const std::uint8_t* pixel(int x, int y) const { return rgb.data() + offset(x, y); }
  std::uint8_t* pixel(int x, int y) { return rgb.data() + offset(x, y); }

  bool operator==(const Image&) const = default;
};

}  // namespace cac::render

// PNG writer/reader: exact round trip, and clear errors for missing or corrupt files.
#include "cac/render/png_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cac/base/error.h"
#include "temp_dir.h"

namespace cac::render {
namespace {

// One scratch directory for the whole test program, removed at exit.
const std::filesystem::path& temp_dir() {
  static const test_support::TempDir kDir("png_io");
  return kDir.path();
}

Image gradient(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      auto* p = img.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x * 7);
      p[1] = static_cast<std::uint8_t>(y * 13);
      p[2] = static_cast<std::uint8_t>((x ^ y) * 3);
    }
  }
  return img;
}

TEST(PngIo, RoundTripIsExact) {
  const Image img = gradient(37, 21);  // odd sizes catch row-stride mistakes
  const auto path = temp_dir() / "round_trip.png";
  write_png(path, img);
  const Image back = read_png(path);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 21);
  EXPECT_TRUE(back == img);
}

TEST(PngIo, FirstRowIsTopOfFile) {
  // The reader returns rows in file order; a red top row must come back first.
  Image img(4, 2);
  img.pixel(0, 0)[0] = 255;
  const auto path = temp_dir() / "top.png";
  write_png(path, img);
  EXPECT_EQ(read_png(path).pixel(0, 0)[0], 255);
  EXPECT_EQ(read_png(path).pixel(0, 1)[0], 0);
}

TEST(PngIo, EncodeIsDeterministic) {
  const Image img = gradient(64, 48);
  EXPECT_EQ(encode_png(img), encode_png(img));
}

TEST(PngIo, MissingFileIsUsageError) {
  EXPECT_THROW(read_png(temp_dir() / "does_not_exist.png"), UsageError);
}

TEST(PngIo, NotAPngIsUsageErrorNamingTheFile) {
  const auto path = temp_dir() / "garbage.png";
  std::ofstream(path) << "this is not a png";
  try {
    read_png(path);
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("garbage.png"), std::string::npos);
  }
}

TEST(PngIo, TruncatedPngIsUsageError) {
  const auto path = temp_dir() / "truncated.png";
  const std::string bytes = encode_png(gradient(32, 32));
  std::ofstream(path, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  EXPECT_THROW(read_png(path), UsageError);
}

TEST(PngIo, EmptyImageIsRejected) { EXPECT_THROW(encode_png(Image{}), RuntimeFailure); }

}  // namespace
}  // namespace cac::render

// libpng glue. libpng reports errors by longjmp, so every function that calls setjmp keeps
// only trivially destructible locals in its frame; C++ containers live in the caller.
#include "cac/render/png_io.h"

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <new>

#include "cac/base/error.h"
#include "cac/base/fileio.h"

namespace cac::render {

namespace {

// zlib level 1 with no row filter: ~2x faster than libpng's defaults for ~25% larger files,
// which is the right trade for frames that only feed ffmpeg (see docs/rendering.md).
constexpr int kFastZlibLevel = 1;
constexpr std::size_t kPngSignatureBytes = 8;
constexpr std::size_t kMessageBytes = 256;

// Error state shared with libpng's callbacks through png_get_error_ptr.
struct PngErrorState {
  char message[kMessageBytes] = {};
};

void on_png_error(png_structp png, png_const_charp msg) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::strncpy(state->message, msg != nullptr ? msg : "unknown libpng error", kMessageBytes - 1);
  png_longjmp(png, 1);
}

void on_png_warning(png_structp /*png*/, png_const_charp /*msg*/) {}  // frames are ours

struct MemoryWriter {
  std::string* out;
};

void write_to_memory(png_structp png, png_bytep data, png_size_t length) {
  auto* writer = static_cast<MemoryWriter*>(png_get_io_ptr(png));
  try {
    writer->out->append(reinterpret_cast<const char*>(data), length);
  } catch (const std::bad_alloc&) {
    png_error(png, "out of memory while encoding PNG");
  }
}

void flush_memory(png_structp /*png*/) {}

// Returns true on success; on failure `state->message` holds libpng's reason.
bool encode_rows(const Image& image, MemoryWriter* writer, PngErrorState* state) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, state, on_png_error, on_png_warning);
  if (png == nullptr) {
    std::strncpy(state->message, "png_create_write_struct failed", kMessageBytes - 1);
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png)) != 0) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, writer, write_to_memory, flush_memory);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, kFastZlibLevel);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, image.pixel(0, y));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

struct MemoryReader {
  const unsigned char* data;
  std::size_t size;
  std::size_t pos;
};

void read_from_memory(png_structp png, png_bytep out, png_size_t length) {
  auto* reader = static_cast<MemoryReader*>(png_get_io_ptr(png));
  if (reader->size - reader->pos < length) png_error(png, "truncated PNG data");
  std::memcpy(out, reader->data + reader->pos, length);
  reader->pos += length;
}

// Two passes so the caller can size the Image between them: header, then rows.
struct DecodeJob {
  png_structp png = nullptr;
  png_infop info = nullptr;
  int width = 0;
  int height = 0;
};

bool decode_header(DecodeJob* job, MemoryReader* reader, PngErrorState* state) {
  job->png = png_create_read_struct(PNG_LIBPNG_VER_STRING, state, on_png_error, on_png_warning);
  if (job->png == nullptr) {
    std::strncpy(state->message, "png_create_read_struct failed", kMessageBytes - 1);
    return false;
  }
  job->info = png_create_info_struct(job->png);
  if (job->info == nullptr || setjmp(png_jmpbuf(job->png)) != 0) return false;
  png_set_read_fn(job->png, reader, read_from_memory);
  png_read_info(job->png, job->info);
  // Normalise every colour type and depth to 8-bit RGB.
  png_set_expand(job->png);
  png_set_strip_16(job->png);
  png_set_strip_alpha(job->png);
  png_set_gray_to_rgb(job->png);
  png_set_interlace_handling(job->png);
  png_read_update_info(job->png, job->info);
  job->width = static_cast<int>(png_get_image_width(job->png, job->info));
  job->height = static_cast<int>(png_get_image_height(job->png, job->info));
  if (png_get_rowbytes(job->png, job->info) !=
      static_cast<png_size_t>(job->width) * Image::kChannels) {
    std::strncpy(state->message, "unexpected row size after conversion", kMessageBytes - 1);
    return false;
  }
  return true;
}

bool decode_rows(DecodeJob* job, png_bytepp rows, PngErrorState* state) {
  (void)state;  // filled by on_png_error through the error pointer
  if (setjmp(png_jmpbuf(job->png)) != 0) return false;
  png_read_image(job->png, rows);
  png_read_end(job->png, nullptr);
  return true;
}

}  // namespace

std::string encode_png(const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * Image::kChannels) {
    throw RuntimeFailure("encode_png: image of " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + " has " + std::to_string(image.rgb.size()) +
                         " bytes");
  }
  std::string out;
  // Fast settings compress a rendered frame to roughly a third of its raw size.
  out.reserve(image.rgb.size() / 2);
  MemoryWriter writer{&out};
  PngErrorState state;
  if (!encode_rows(image, &writer, &state)) {
    throw RuntimeFailure(std::string("encode_png: ") + state.message);
  }
  return out;
}

void write_png(const std::filesystem::path& path, const Image& image) {
  std::string bytes;
  try {
    bytes = encode_png(image);
  } catch (const RuntimeFailure& e) {
    throw RuntimeFailure(path.string() + ": " + e.what());
  }
  write_file_atomic(path, bytes);
}

Image read_png(const std::filesystem::path& path) {
  const std::string bytes = read_file(path);
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() < kPngSignatureBytes || png_sig_cmp(data, 0, kPngSignatureBytes) != 0) {
    throw UsageError(path.string() + ": not a PNG file");
  }
  MemoryReader reader{data, bytes.size(), 0};
  PngErrorState state;
  DecodeJob job;
  Image image;
  bool ok = decode_header(&job, &reader, &state);
  if (ok) {
    image = Image(job.width, job.height);
    std::vector<png_bytep> rows(static_cast<std::size_t>(job.height));
    for (int y = 0; y < job.height; ++y) rows[static_cast<std::size_t>(y)] = image.pixel(0, y);
    ok = decode_rows(&job, rows.data(), &state);
  }
  png_destroy_read_struct(&job.png, &job.info, nullptr);
  if (!ok) throw UsageError(path.string() + ": invalid PNG: " + state.message);
  return image;
}

}  // namespace cac::render

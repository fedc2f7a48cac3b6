// Runs gnuplot as a child process (base/subprocess.h) on a script fed to its stdin, with the PNG
// it draws to its stdout checked whole and only then written into place.
#include "cac/apps/gnuplot.h"

#include <algorithm>
#include <array>
#include <string_view>
#include <vector>

#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/fileio.h"
#include "cac/base/interrupt.h"
#include "cac/base/subprocess.h"

namespace cac::app {

namespace {

// A PNG ends with the 12 bytes of its IEND chunk: length 0, type "IEND", its CRC.
constexpr std::array<unsigned char, 12> kPngTrailer = {0,   0,   0,    0,    'I',  'E',
                                                       'N', 'D', 0xAE, 0x42, 0x60, 0x82};
constexpr std::array<unsigned char, 8> kPngSignature = {0x89, 'P',  'N',  'G',
                                                        '\r', '\n', 0x1A, '\n'};

bool bytes_equal(std::string_view bytes, std::size_t at, const unsigned char* want, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (static_cast<unsigned char>(bytes[at + i]) != want[i]) return false;
  }
  return true;
}

// True if `png` is a whole PNG file: its signature first, its IEND chunk last.
bool png_complete(std::string_view png) {
  if (png.size() < kPngSignature.size() + kPngTrailer.size()) return false;
  return bytes_equal(png, 0, kPngSignature.data(), kPngSignature.size()) &&
         bytes_equal(png, png.size() - kPngTrailer.size(), kPngTrailer.data(), kPngTrailer.size());
}

}  // namespace

bool gnuplot_available() { return executable_on_path("gnuplot"); }

std::string gnuplot_text(std::string_view text) {
  std::string out = "'";
  // gnuplot's own escape of a quote, doubling it, fails where two pairs meet or at the start
  // ('''x' ends after two quotes): a quote is shown as \x27 instead, so none ever reaches the
  // literal but its two delimiters.
  out += excerpt_middle(text, kPlotTextChars, "'");
  return out + "'";
}

std::string gnuplot_datablock(std::string_view name, std::string_view text) {
  std::string out = "$";
  out += name;
  out += " << EOD\n";
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string line(text.substr(start, end - start));
    for (char& c : line) {
      const bool plain = (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') ||
                         (c >= 'A' && c <= 'Z') || c == '.' || c == ',' || c == '+' || c == '-' ||
                         c == '_' || c == ' ';
      if (!plain) c = '?';
    }
    if (line == "EOD") line = "#EOD";
    out += line + "\n";
    start = end + 1;
  }
  return out + "EOD\n";
}

std::string run_gnuplot(const std::string& script, const std::filesystem::path& png) {
  if (!gnuplot_available())
    return "gnuplot not found on PATH (apt-get install gnuplot-nox); no plot written";
  // /dev/stdin as the script file: gnuplot stops at the first error, as with any script file
  // (read as plain stdin it would go on). gnuplot's warnings would break the one-line-per-error
  // contract of the CLI: Subprocess keeps its stderr to itself.
  Subprocess gnuplot({"gnuplot", "/dev/stdin"}, Subprocess::Stdin::Pipe,
                     Subprocess::Stdout::Capture);
  const std::string text = script + "\n";
  gnuplot.write_stdin(text.data(), text.size());  // a failure shows in the exit below
  const ProcessExit done = gnuplot.wait();
  throw_if_interrupted();  // gnuplot may have got the terminal's SIGINT too
  if (!done.started) return "cannot start gnuplot";
  if (!done.ok()) return "gnuplot failed to draw " + excerpt_path(png.string());
  // gnuplot exits 0 even when its output could not be written: a missing, empty or unfinished
  // PNG is a failed plot, never written into place.
  if (done.stdout_overflow || !png_complete(done.stdout_data)) {
    return "gnuplot drew no complete PNG for " + excerpt_path(png.string());
  }
  write_file_atomic(png, done.stdout_data);
  return {};
}

}  // namespace cac::app

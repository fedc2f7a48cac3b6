// Escaping and shortening of quoted input text (see excerpt.h).
#include "cac/base/excerpt.h"

#include <array>
#include <vector>

namespace cac {

namespace {

constexpr char kPrintableFirst = 0x20;  // space
constexpr char kPrintableLast = 0x7e;   // '~'
constexpr unsigned kNibbleBits = 4;
constexpr unsigned kNibbleMask = 0xF;
constexpr const char* kEllipsis = "...";
constexpr std::size_t kEllipsisChars = 3;

bool printable_ascii(char c) { return c >= kPrintableFirst && c <= kPrintableLast; }

// One byte as \xNN.
void append_escape(std::string& out, char c) {
  static constexpr std::array<char, 16> kHex = {'0', '1', '2', '3', '4', '5', '6', '7',
                                                '8', '9', 'a', 'b', 'c', 'd', 'e', 'f'};
  const auto b = static_cast<unsigned char>(c);
  out += "\\x";
  out += kHex[b >> kNibbleBits];
  out += kHex[b & kNibbleMask];
}

// The length of the well-formed UTF-8 sequence of a code point >= U+00A0 at text[i], or 0
// (malformed, overlong, a surrogate, beyond U+10FFFF, or a C1 control U+0080..U+009F).
std::size_t utf8_length(std::string_view text, std::size_t i) {
  constexpr unsigned kTwoLead = 0xC0;
  constexpr unsigned kThreeLead = 0xE0;
  constexpr unsigned kFourLead = 0xF0;
  constexpr unsigned kContMask = 0xC0;
  constexpr unsigned kCont = 0x80;
  const auto b0 = static_cast<unsigned char>(text[i]);
  std::size_t n = 0;
  unsigned cp = 0;
  if ((b0 & 0xE0U) == kTwoLead) {
    n = 2;
    cp = b0 & 0x1FU;
  } else if ((b0 & 0xF0U) == kThreeLead) {
    n = 3;
    cp = b0 & 0x0FU;
  } else if ((b0 & 0xF8U) == kFourLead) {
    n = 4;
    cp = b0 & 0x07U;
  } else {
    return 0;
  }
  if (i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    const auto b = static_cast<unsigned char>(text[i + k]);
    if ((b & kContMask) != kCont) return 0;
    cp = (cp << 6U) | (b & 0x3FU);
  }
  constexpr unsigned kMinTwo = 0xA0;  // U+0080..U+009F are the C1 controls
  constexpr unsigned kMinThree = 0x800;
  constexpr unsigned kMinFour = 0x10000;
  constexpr unsigned kSurrogateFirst = 0xD800;
  constexpr unsigned kSurrogateLast = 0xDFFF;
  constexpr unsigned kMaxCodePoint = 0x10FFFF;
  const unsigned min = n == 2 ? kMinTwo : n == 3 ? kMinThree : kMinFour;
  if (cp < min || cp > kMaxCodePoint) return 0;
  if (cp >= kSurrogateFirst && cp <= kSurrogateLast) return 0;
  return n;
}

}  // namespace

std::string excerpt(std::string_view text, std::size_t max_chars) {
  std::string out;
  for (const char c : text) {
    if (out.size() >= max_chars) return out + kEllipsis;
    if (printable_ascii(c)) {
      out += c;
    } else {
      append_escape(out, c);
    }
  }
  return out;
}

std::string excerpt_middle(std::string_view text, std::size_t max_chars,
                           std::string_view also_escape) {
  // Each input byte becomes one unit of output (itself, or its \xNN): a cut falls between
  // units, never inside an escape.
  std::string escaped;
  std::vector<std::size_t> starts;  // where each unit begins in `escaped`
  starts.reserve(text.size());
  for (const char c : text) {
    starts.push_back(escaped.size());
    if (printable_ascii(c) && also_escape.find(c) == std::string_view::npos) {
      escaped += c;
    } else {
      append_escape(escaped, c);
    }
  }
  if (escaped.size() <= max_chars) return escaped;
  const std::size_t budget = max_chars > kEllipsisChars ? max_chars - kEllipsisChars : 0;
  const std::size_t head_budget = budget / 4;
  // The head: whole units within its budget; the tail: whole units from the end within the rest.
  std::size_t head_units = 0;
  while (head_units + 1 < starts.size() && starts[head_units + 1] <= head_budget) ++head_units;
  const std::size_t head_end = starts[head_units];
  std::size_t tail_start = escaped.size();
  for (std::size_t u = starts.size(); u > head_units; --u) {
    if (escaped.size() - starts[u - 1] > budget - head_end) break;
    tail_start = starts[u - 1];
  }
  return escaped.substr(0, head_end) + kEllipsis + escaped.substr(tail_start);
}

std::string terminal_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (printable_ascii(c) || c == '\n' || c == '\t') {
      out += c;
      ++i;
      continue;
    }
    if (const std::size_t n = utf8_length(text, i); n > 0) {
      out.append(text.substr(i, n));
      i += n;
      continue;
    }
    append_escape(out, c);
    ++i;
  }
  return out;
}

}  // namespace cac

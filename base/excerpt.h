// Safe quoting of input text in messages and on the terminal: a bad file's bytes may be binary
// or one huge line, and the CLI's contract is one readable stderr line; a path keeps its end
// (the file's name) when it is shortened.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace cac {

// Characters of input text an error message quotes at most; longer text ends in "...".
inline constexpr std::size_t kExcerptChars = 60;
// Characters of a path a message shows whole: longer ones lose their middle, never their end.
inline constexpr std::size_t kPathChars = 400;

// `text` with every byte outside printable ASCII (controls, DEL, bytes >= 0x80) written as
// \xNN, and cut after `max_chars` output characters with "..." appended.
std::string excerpt(std::string_view text, std::size_t max_chars = kExcerptChars);

// The same escaping, but text longer than `max_chars` loses its middle: about a quarter of
// the bound from its start, "...", and the rest from its end. For text whose end matters: a
// path (the file's name is its end), a whole message (its last words say what went wrong).
// Bytes in `also_escape` are written as \xNN too (a quote, for a literal that cannot hold one).
std::string excerpt_middle(std::string_view text, std::size_t max_chars,
                           std::string_view also_escape = {});
inline std::string excerpt_path(std::string_view path, std::size_t max_chars = kPathChars) {
  return excerpt_middle(path, max_chars);
}

// Text from an input (a preset's summary, a label from a CSV file) as it may be printed on a
// terminal: newlines and tabs stay, well-formed UTF-8 stays, and every other control byte
// (ESC, CR, NUL, ...), C1 control and malformed byte is written as \xNN, so no input can move
// the cursor, recolour or retitle the terminal or hide what precedes it.
std::string terminal_text(std::string_view text);

}  // namespace cac

// Plots through gnuplot (pngcairo terminal). A script holds no path and no input text outside a
// string literal made by gnuplot_text: its data are inline datablocks, its output is gnuplot's
// stdout (captured), and it reaches gnuplot on a pipe. A missing gnuplot is reported, not
// fatal: the CSV results stay valid.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace cac::app {

// True if a `gnuplot` executable is on PATH.
bool gnuplot_available();

// Runs gnuplot on `script` (its text, fed on stdin; gnuplot stops at its first error), whose
// `set output` names no file: the PNG gnuplot writes to its stdout is checked whole and only then
// written to `png` (write_file_atomic), so a failed plot never leaves a half file. Returns an
// empty string on success, otherwise a one-line reason for a plot that could not be drawn
// (gnuplot missing or failing), which callers report as a warning. A plot that was drawn but
// could not be written (a full disk) throws RuntimeFailure naming `png`, and leaves neither
// `png` nor a temporary file.
std::string run_gnuplot(const std::string& script, const std::filesystem::path& png);

// Characters of input text a plot shows at most (a title, a legend entry): longer text loses
// its middle.
inline constexpr std::size_t kPlotTextChars = 200;

// The one way input text (a preset's name, a label, a path) enters a gnuplot script: a
// single-quoted string literal, inside which gnuplot substitutes nothing (no backquoted
// command, no macro, no escape). Every byte outside printable ASCII, and the quote ', is shown
// as \xNN (so no newline can end the command, no quote end the literal), and the text is cut
// to kPlotTextChars.
// Use it with `noenhanced` text, so that _ ^ { } @ & ~ are shown as they are.
std::string gnuplot_text(std::string_view text);

// `text` (a CSV the suite wrote) as the datablock $NAME: every line as data, any byte outside
// digits, letters, space and . , + - _ shown as ?, so no line can end the block or be a command.
std::string gnuplot_datablock(std::string_view name, std::string_view text);

}  // namespace cac::app

// A model of how gnuplot reads a script, for the tests and the plot-text fuzz target: which
// bytes are code and which are string literals. The property it serves: input text reaches a
// plot script only inside string literals, so the script's code with the literals' contents
// removed (code_of) is the same for any input text as for a harmless one of the same length.
//
// gnuplot's rules modelled (gnuplot 5.4): a single-quoted string ends at the next ' (gnuplot
// reads a doubled '' as a quote only in some places: the model takes none, and gnuplot_text
// writes none), and nothing inside it is substituted (no `command`, no @macro, no escape); a
// double-quoted string takes backslash escapes and IS subject to `command` substitution; # out
// of a string starts a comment; a line ending in a backslash continues on the next; every
// line between "$NAME << EOD" and "EOD" is data.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace cac::test {

struct GnuplotScan {
  std::string code;                  // every literal's content removed, its quotes kept
  std::vector<std::string> singles;  // the contents of the single-quoted literals
  std::vector<std::string> doubles;  // the raw contents of the double-quoted literals
  bool open_literal = false;         // a literal ran to the end of its line
  bool continued_line = false;       // a line of code ended in a backslash
  bool control_bytes = false;        // a byte below 0x20 (but '\n') or 0x7f outside data
};

inline GnuplotScan scan_gnuplot(std::string_view script) {
  GnuplotScan out;
  std::string terminator;  // non-empty: inside a datablock
  std::size_t start = 0;
  while (start < script.size()) {
    std::size_t end = script.find('\n', start);
    if (end == std::string_view::npos) end = script.size();
    const std::string_view line = script.substr(start, end - start);
    start = end + 1;
    if (!terminator.empty()) {
      out.code += line == terminator ? std::string(line) : std::string("<data>");
      out.code += '\n';
      if (line == terminator) terminator.clear();
      continue;
    }
    if (line.size() > 1 && line[0] == '$') {
      const std::size_t mark = line.find(" << ");
      if (mark != std::string_view::npos) terminator = std::string(line.substr(mark + 4));
    }
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) out.control_bytes = true;
      if (c == '\'') {
        std::string content;
        bool closed = false;
        for (++i; i < line.size(); ++i) {
          if (line[i] == '\'') {
            closed = true;
            break;
          }
          content += line[i];
        }
        out.open_literal |= !closed;
        out.singles.push_back(content);
        out.code += "''";
        continue;
      }
      if (c == '"') {
        std::string content;
        bool closed = false;
        for (++i; i < line.size(); ++i) {
          if (line[i] == '\\' && i + 1 < line.size()) {
            content += line.substr(i, 2);
            ++i;
          } else if (line[i] == '"') {
            closed = true;
            break;
          } else {
            content += line[i];
          }
        }
        out.open_literal |= !closed;
        out.doubles.push_back(content);
        out.code += "\"\"";
        continue;
      }
      if (c == '#') {
        out.code += line.substr(i);
        break;
      }
      out.code += c;
    }
    if (!line.empty() && line.back() == '\\') out.continued_line = true;
    out.code += '\n';
  }
  return out;
}

}  // namespace cac::test

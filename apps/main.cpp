// Entry point of the `cac` binary: parses the subcommand, maps errors to exit codes
// (0 done, 1 runtime failure, 2 bad usage or input) and prints them as one stderr line.
#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <string_view>

#include "cac/apps/commands.h"
#include "cac/apps/task_help.h"
#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/interrupt.h"

namespace cac::app {

std::vector<CommandEntry>& command_registry() {
  static std::vector<CommandEntry> registry;
  return registry;
}

int& exit_code() {
  static int code = 0;
  return code;
}

}  // namespace cac::app

namespace {

// Characters of an error message printed at most: the rest of a message that quotes too much
// of a bad input is cut. Room for the longest legitimate message: an unknown --algo lists every
// preset (26 names, about 560 characters).
constexpr std::size_t kMaxMessageChars = 1000;

// CLI11 messages can span lines; the contract is one readable stderr line, so bytes of a bad
// input that reached the message unescaped (e.g. through a JSON parser's) are escaped here. A
// message too long loses its middle: its start names the flag or file, its end what is wrong.
std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return cac::excerpt_middle(s, kMaxMessageChars);
}

// One line on stderr in one write: ranks of an MPI sweep (or any processes sharing the stream)
// that fail together then print whole lines, never a line interleaved with another's.
void say(std::string_view prefix, std::string_view message) {
  std::string whole(prefix);
  whole += message;
  whole += '\n';
  std::cerr.write(whole.data(), static_cast<std::streamsize>(whole.size()));
  std::cerr.flush();
}

// SIGINT or SIGTERM stopped the command: one line, exit 128 + the signal.
int report_interrupt(const cac::Interrupted& e) {
  say("cac: ", std::string(e.what()) + "; finished results are written");
  return e.exit_code();
}

// The whole command line; main() only guards it against what escapes.
int run(int argc, char** argv) {
  CLI::App app{
      "cac: connectionist actor-critic with local learning rules (Johard & Ruffaldi, ICRA 2014).\n"
      "Cart-pole balancing on Bullet, two-cue conditioning, off-screen rendering."};
  app.require_subcommand(1);
  cac::install_interrupt_handlers();
  app.set_version_flag("--version", std::string("cac ") + CAC_VERSION);
  try {
    auto& registry = cac::app::command_registry();
    std::sort(registry.begin(), registry.end(),
              [](const auto& a, const auto& b) { return a.order < b.order; });
    for (auto& entry : registry) entry.setup(app);
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    cac::app::describe_for_help();
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    cac::app::describe_for_help();
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    say("cac: error: ", one_line(e.what()));
    return 2;
  } catch (const cac::UsageError& e) {
    say("cac: error: ", one_line(e.what()));
    return 2;
  } catch (const cac::Interrupted& e) {
    return report_interrupt(e);
  } catch (const cac::RuntimeFailure& e) {
    // A child (gnuplot, ffmpeg) that got the terminal's SIGINT too fails first: still an
    // interrupt, and its half output is already removed.
    if (const int sig = cac::interrupt_signal(); sig != 0)
      return report_interrupt(cac::Interrupted(sig));
    say("cac: failure: ", one_line(e.what()));
    return 1;
  } catch (const std::exception& e) {
    say("cac: failure: ", one_line(e.what()));
    return 1;
  }
  return cac::app::exit_code();
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (...) {  // e.g. std::bad_alloc while building the parser: still one line, exit 1
    std::cerr << "cac: failure: internal error before the command ran\n";
    return 1;
  }
}

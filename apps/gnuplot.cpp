// Runs gnuplot as a child process on a script file, with the output renamed into place.
#include "apps/gnuplot.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <string_view>
#include <system_error>
#include <vector>

extern char** environ;

namespace cac::app {

namespace {

bool executable_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) continue;
    const std::filesystem::path p = std::filesystem::path(dir) / name;
    if (::access(p.c_str(), X_OK) == 0) return true;
  }
  return false;
}

std::string replace_all(std::string s, std::string_view from, const std::string& to) {
  for (std::size_t pos = s.find(from); pos != std::string::npos; pos = s.find(from, pos + to.size())) {
    s.replace(pos, from.size(), to);
  }
  return s;
}

}  // namespace

bool gnuplot_available() { return executable_on_path("gnuplot"); }

std::string gnuplot_quote(const std::filesystem::path& p) {
  std::string out = "'";
  for (char c : p.string()) {
    if (c == '\'') out += "''";
    else out += c;
  }
  return out + "'";
}

std::string run_gnuplot(const std::string& script, const std::filesystem::path& png) {
  if (!gnuplot_available()) return "gnuplot not found on PATH (apt-get install gnuplot-nox); no plot written";
  std::filesystem::path tmp_png = png;
  tmp_png += ".tmp." + std::to_string(::getpid()) + ".png";
  std::filesystem::path script_file = png;
  script_file += ".tmp." + std::to_string(::getpid()) + ".gp";
  {
    std::ofstream out(script_file);
    out << replace_all(script, "@OUTPUT@", gnuplot_quote(tmp_png)) << "\n";
    if (!out) return "cannot write gnuplot script " + script_file.string();
  }
  std::string script_path = script_file.string();
  std::string prog = "gnuplot";
  std::vector<char*> argv{prog.data(), script_path.data(), nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  // gnuplot's warnings would break the one-line-per-error contract of the CLI.
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  std::error_code ec;
  if (rc != 0) {
    std::filesystem::remove(script_file, ec);
    return "cannot start gnuplot";
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::filesystem::remove(script_file, ec);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !std::filesystem::exists(tmp_png)) {
    std::filesystem::remove(tmp_png, ec);
    return "gnuplot failed to draw " + png.string();
  }
  std::filesystem::rename(tmp_png, png, ec);
  if (ec) return "cannot rename plot into " + png.string();
  return {};
}

}  // namespace cac::app

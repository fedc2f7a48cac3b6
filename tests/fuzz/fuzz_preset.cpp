// Fuzz target: preset files from someone else (`--algo my.json`, or a CAC_DATA_DIR of them). The
// input is up to two preset files, a.json and b.json, split at the first NUL byte (JSON holds
// none), written into a fixed scratch folder beside a copy of the shipped presets and tasks: so
// their names are known, and an alias or extends in one can name the other, itself ("a", or
// the file "a.json" beside it) or a shipped preset. The folder is read as a preset store, as
// `cac presets` does with CAC_DATA_DIR, every learner of it resolved on every task, then a.json
// resolved as a file, as `cac train --algo a.json` would, and each resolved configuration goes
// through the up-front trial checks. The folder is removed at exit.
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "cac/tasks/cartpole/trial_limits.h"
#include "cac/tasks/presets/preset_store.h"
#include "cac/tasks/presets/run_resolver.h"
#include "fuzz_target.h"

namespace {

namespace fs = std::filesystem;

constexpr double kPaperDt = 0.01;  // [s]
constexpr std::string_view kFolderPrefix = "cac_fuzz_preset.";

// True for a name of ours ("<prefix><pid><suffix>") whose process has ended.
bool dead_leftover(const std::string& name, std::string_view prefix, std::string_view suffix) {
  if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0) return false;
  if (name.substr(name.size() - suffix.size()) != suffix) return false;
  const std::string pid = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (pid.size() > 9 || pid.find_first_not_of("0123456789") != std::string::npos) return false;
  return ::kill(std::stoi(pid), 0) != 0 && errno == ESRCH;
}

// The scratch folder: the shipped presets (learners and tasks) copied. Folders of fuzzers that
// died (a crash ends the process without its atexit), and the files of this target's earlier
// form (cac_fuzz_preset_<pid>.json), are removed: ours alone, of processes that are gone.
fs::path make_scratch() {
  const fs::path tmp = fs::temp_directory_path();
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(tmp, ec)) {
    const std::string name = e.path().filename().string();
    if (dead_leftover(name, kFolderPrefix, "") ||
        dead_leftover(name, "cac_fuzz_preset_", ".json")) {
      fs::remove_all(e.path(), ec);
    }
  }
  fs::path d = tmp / (std::string(kFolderPrefix) + std::to_string(::getpid()));
  fs::remove_all(d, ec);
  fs::copy(cac::tasks::PresetStore::shipped().dir(), d, fs::copy_options::recursive);
  return d;
}

void remove_scratch();

const fs::path& scratch() {
  static const fs::path kDir = make_scratch();
  // Registered once kDir is made, so it runs before kDir is destroyed.
  static const bool kRegistered = std::atexit(remove_scratch) == 0;
  (void)kRegistered;
  return kDir;
}

void remove_scratch() {
  std::error_code ignored;
  fs::remove_all(scratch(), ignored);
}

void write(const fs::path& file, std::string_view bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

void check_all(const cac::tasks::PresetStore& store, const std::string& name) {
  for (const auto& task : store.task_names()) {
    cac::fuzz::run_refusing([&] {
      const cac::tasks::LearnerRun run =
          cac::tasks::resolve_learner(store, name, task, std::nullopt);
      cac::tasks::check_trial(run.cfg, kPaperDt, "--dt");
    });
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path& dir = scratch();
  const std::string_view input = cac::fuzz::text_of(data, size);
  const std::size_t nul = input.find('\0');
  write(dir / "a.json", input.substr(0, nul));
  const bool two = nul != std::string_view::npos;
  std::error_code ec;
  if (two) {
    write(dir / "b.json", input.substr(nul + 1));
  } else {
    fs::remove(dir / "b.json", ec);
  }
  // The folder as a data folder: a.json and b.json are learners beside the shipped ones.
  cac::fuzz::run_refusing([&] {
    const cac::tasks::PresetStore store(dir);
    for (const char* name : {"a", "b"}) check_all(store, name);
  });
  // a.json as a file given to --algo, resolved against the shipped store.
  check_all(cac::tasks::PresetStore::shipped(), (dir / "a.json").string());
  return 0;
}

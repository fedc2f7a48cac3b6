// The one output rule of every command (docs/robustness.md, "Trust"): a command writes only into
// its --out folder (write_file_atomic, under the folder's lock) or to a path a flag names (this
// file). A flag's path never names one of the run's inputs; an existing regular file is replaced
// only with --overwrite, and atomically; a character device or FIFO (/dev/stdout, /dev/null, a
// pipe) is written through as a stream, never renamed over; a symbolic link is written through
// to its target, never replaced. Also: the temporary names the suite writes under, and their
// removal after a killed run.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cac {

// ---- the run's inputs ----

// Records that this process read `file` as an input (read_file does so for every file it
// reads): an output path a flag names may never be one of them.
void note_input(const std::filesystem::path& file);
// The recorded input that is the same file as `p` (same device and inode: a hard link or a
// symbolic link to it counts), if any.
std::optional<std::filesystem::path> recorded_input(const std::filesystem::path& p);

// ---- temporary files ----

// A fresh temporary name beside `target`: "<target>.tmp.<pid>.<n>", unique per process and call.
std::filesystem::path temp_path_for(const std::filesystem::path& target);
// True if `name` is a temporary name the suite makes (or made in earlier versions) for a file
// named `target`: "<target>.tmp.<pid>.<n>", "<target>.tmp.<pid>", "<target>.tmp.<pid>.png" or
// "<target>.tmp.<pid>.gp". `target` ending in '*' matches every name with that prefix
// ("frame_*"). The writer's pid goes to *pid if given.
bool is_temp_name(std::string_view name, std::string_view target, long* pid = nullptr);
// Removes, in `dir`, the temporary files of `targets` (names in `dir`, "frame_*" by prefix) a
// killed writer left behind. For a folder whose lock the caller holds: no other cac writes
// those names there. Other files are never touched.
void remove_stale_temps(const std::filesystem::path& dir, const std::vector<std::string>& targets);
// Removes the temporary files of `target` (a path a flag names: no lock covers it) whose
// writing process no longer exists.
void remove_dead_temps(const std::filesystem::path& target);

// ---- a path a flag names ----

enum class OutputKind {
  Create,    // nothing there: a new file, written to a temporary name and renamed into place
  Replace,   // a regular file (or a link's regular target) and --overwrite: replaced atomically
  Stream,    // a character device or FIFO: opened and written through
  StdStream  // this process's own stdout or stderr (however named): written to that descriptor
};

struct OutputTarget {
  OutputKind kind = OutputKind::Create;
  std::filesystem::path path;  // what is created, replaced (a link's target) or opened
  int fd = -1;                 // StdStream: 1 or 2
};

// Where FLAG's path `p` is written by the rule. Throws UsageError naming the flag and the path
// for an empty path, a folder, a link to nothing, a block device or socket, one of the run's
// inputs (recorded_input), or an existing regular file without `overwrite`. Call it before the
// run's work, so a refusal costs nothing; the writers below check again.
OutputTarget output_target(std::string_view flag, const std::filesystem::path& p, bool overwrite);

// Writes `content` to FLAG's path by the rule. Throws what output_target throws, and
// RuntimeFailure naming the path on an I/O error (a full disk, /dev/full, a FIFO nobody reads),
// leaving no partial file and no temporary file behind.
void write_output(std::string_view flag, const std::filesystem::path& p, const std::string& content,
                  bool overwrite);

// For an output another program writes (ffmpeg): the temporary file it should write, beside
// the file it will become (so the final rename stays on one file system), or in the system's
// temporary folder for a stream. Then commit_output moves it to FLAG's path by the rule (a
// rename, or a copy into the stream) and removes it; discard it with std::filesystem::remove.
std::filesystem::path output_temp_path(std::string_view flag, const std::filesystem::path& p,
                                       bool overwrite);
void commit_output(std::string_view flag, const std::filesystem::path& p,
                   const std::filesystem::path& tmp, bool overwrite);
// Removes what output_temp_path gave a killed writer of `p` (whose target is `t`): the
// temporary files beside the target, or a stream's in the system's temporary folder, of
// processes that no longer exist.
void remove_dead_output_temps(const OutputTarget& t, const std::filesystem::path& p);

}  // namespace cac

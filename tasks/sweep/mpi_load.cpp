// Loads libcac_mpi.so from beside the running binary and checks its table's version.
#include "cac/tasks/sweep/mpi_load.h"

#include <dlfcn.h>

#include <string>
#include <system_error>

#include "cac/base/error.h"

namespace cac::tasks::mpi {

namespace {

// The fix, in every message: the Debian package of the plugin (which pulls Open MPI in), or a
// build that has one.
constexpr const char* kHowToGet =
    "install it with apt-get install cac-mpi (which brings Open MPI's libopenmpi3), or build cac "
    "with libopenmpi-dev installed";

[[noreturn]] void refuse(const std::filesystem::path& path, const std::string& why) {
  throw RuntimeFailure("an MPI sweep needs the plugin " + path.string() + ", which " + why + ": " +
                       kHowToGet);
}

const CacMpiTransport& load() {
  const std::filesystem::path path = plugin_path();
  // RTLD_LOCAL: the plugin's MPI symbols stay out of the binary's namespace.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    // dlerror() names the path first when the file itself is missing: said once is enough.
    const char* err = dlerror();
    std::string why = err != nullptr ? err : "unknown error";
    if (const std::string prefix = path.string() + ": "; why.starts_with(prefix)) {
      why.erase(0, prefix.size());
    }
    refuse(path, "does not load (" + why + ")");
  }
  auto entry = reinterpret_cast<CacMpiTransportFn>(dlsym(handle, kCacMpiTransportSymbol));
  if (entry == nullptr) refuse(path, std::string("has no ") + kCacMpiTransportSymbol);
  const CacMpiTransport* table = entry();
  if (table == nullptr || table->version != kCacMpiTransportVersion) {
    refuse(path, "is of another cac version (transport " +
                     std::to_string(table != nullptr ? table->version : 0) + ", this cac needs " +
                     std::to_string(kCacMpiTransportVersion) + ")");
  }
  // Never dlclose'd: MPI keeps threads and handlers of its own until the process ends.
  return *table;
}

}  // namespace

std::filesystem::path plugin_path() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) {
    throw RuntimeFailure(
        "an MPI sweep needs the plugin libcac_mpi.so beside this cac, but "
        "/proc/self/exe does not say where cac is (" +
        ec.message() + ")");
  }
  return (exe.parent_path() / ".." / "lib" / "cac" / "libcac_mpi.so").lexically_normal();
}

const CacMpiTransport& load_transport() {
  static const CacMpiTransport& table = load();
  return table;
}

}  // namespace cac::tasks::mpi

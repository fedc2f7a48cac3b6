// A per-process scratch directory for render tests, removed at scope exit. The pid in its
// name keeps concurrent ctest -j runs (and other checkouts' runs) apart.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace cac::render::test_support {

class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("cac_render_test_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace cac::render::test_support

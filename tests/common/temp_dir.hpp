// A fresh directory under the system's temporary directory, removed with everything in it when
// the test leaves its scope (also when an assertion ends the test early).
#pragma once

#include <filesystem>
#include <random>
#include <string>
#include <system_error>

namespace sb::test {

struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& prefix) {
    std::random_device device;
    path = std::filesystem::temp_directory_path() / (prefix + std::to_string(device()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

} // namespace sb::test

// A test's own scratch folder, <tmp>/hdisim_<name>_<pid>: per process, because ctest
// runs each test as a process of its own and several at once.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace test_support {

// Removed first, and created again when `create`.
inline std::filesystem::path fresh_dir(const std::string& name, bool create = false) {
  const auto d = std::filesystem::temp_directory_path() / ("hdisim_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  if (create) std::filesystem::create_directories(d);
  return d;
}

}  // namespace test_support

#pragma once
// Test helper: files written for one test process under the temporary folder.
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace fibtree::test {

/// temp/<prefix>-<pid>, created on first use; each test program names its own prefix.
inline std::filesystem::path scratchDir(const std::string& prefix) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / (prefix + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

/// Writes `text` to scratchDir(prefix)/name (sub-folders created) and returns the path.
inline std::filesystem::path writeScratchFile(const std::string& prefix, const std::string& name, const std::string& text) {
  const std::filesystem::path path = scratchDir(prefix) / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
  return path;
}

}  // namespace fibtree::test

// Shared test fixture: scratch files below the build folder (BEADPACK_BINARY_DIR, set for the
// test targets by tests/CMakeLists.txt).
#pragma once

#include <filesystem>
#include <string>

namespace bp::fixture {

/// BEADPACK_BINARY_DIR/folder/name, the folder created if needed.
inline std::string scratchFile(const std::string& folder, const std::string& name) {
  const auto dir = std::filesystem::path(BEADPACK_BINARY_DIR) / folder;
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

}  // namespace bp::fixture

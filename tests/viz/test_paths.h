// Test helper: where viz tests write their pictures.
#pragma once

#include <filesystem>
#include <string>

namespace viscon::test {

/// `name` inside the folder `suite` of the system's temporary directory (created).
inline std::string outPath(const std::string& suite, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / suite;
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

}  // namespace viscon::test

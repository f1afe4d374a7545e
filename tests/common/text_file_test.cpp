#include "viscon/common/text_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "viscon/common/error.h"

namespace viscon {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string errorOf(const std::string& path) {
  try {
    readTextFile(path, "scene file");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TextFile, ReadsTheWholeFile) {
  const fs::path p = fs::temp_directory_path() / ("viscon_text_file_" + std::to_string(::getpid()));
  std::string text(200000, 'x');
  text += "\nend\n";
  std::ofstream(p, std::ios::binary) << text;
  EXPECT_EQ(readTextFile(p.string(), "scene file"), text);
  std::ofstream(p, std::ios::binary).close();
  EXPECT_EQ(readTextFile(p.string(), "scene file"), "");
  fs::remove(p);
}

TEST(TextFile, MissingFilesAndFoldersSayWhatTheyAre) {
  EXPECT_THAT(errorOf("/nonexistent/scene.yaml"),
              AllOf(HasSubstr("/nonexistent/scene.yaml: cannot read the scene file"),
                    HasSubstr("No such file")));
  const std::string dir = fs::temp_directory_path().string();
  EXPECT_THAT(errorOf(dir), HasSubstr(dir + ": is a directory; expected a scene file"));
}

}  // namespace
}  // namespace viscon

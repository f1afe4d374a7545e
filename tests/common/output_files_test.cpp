#include "viscon/common/output_files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>

#include "viscon/common/error.h"

namespace viscon {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A fresh folder per test, removed afterwards.
class OutputFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("viscon_output_files_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  // The names in the folder, sorted: temporaries included.
  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  static std::string contents(const std::string& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  fs::path dir_;
};

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_F(OutputFilesTest, CommitRenamesEveryFileIntoPlace) {
  const std::size_t committed = OutputFiles::discardAll();
  {
    OutputFiles out;
    out.add(path("a.json"), "--json");
    out.add(path("b.svg"), "--svg");
    out.write(path("a.json"), "{}\n");
    out.write(path("b.svg"), "<svg/>");
    // Until commit only hidden temporaries exist.
    for (const std::string& n : listing()) EXPECT_EQ(n[0], '.') << n;
    out.commit();
  }
  EXPECT_EQ(OutputFiles::discardAll(), committed + 2);  // what a signal handler reports
  EXPECT_EQ(listing(), (std::vector<std::string>{"a.json", "b.svg"}));
  EXPECT_EQ(contents(path("a.json")), "{}\n");
  EXPECT_EQ(contents(path("b.svg")), "<svg/>");
  // A plain file's permissions, not mkstemp's private 0600.
  const auto perms = fs::status(path("a.json")).permissions();
  EXPECT_NE(perms & fs::perms::owner_read, fs::perms::none);
  EXPECT_EQ(perms & fs::perms::owner_exec, fs::perms::none);
}

TEST_F(OutputFilesTest, WithoutCommitNothingIsLeftAndOldFilesKeepTheirContents) {
  std::ofstream(path("old.json")) << "old";
  {
    OutputFiles out;
    out.add(path("old.json"), "--json");
    out.add(path("new.png"), "--png");
    out.write(path("old.json"), "new");
    // The command fails here (an exception, or an interrupt): no commit.
  }
  EXPECT_EQ(listing(), std::vector<std::string>{"old.json"});
  EXPECT_EQ(contents(path("old.json")), "old");
}

TEST_F(OutputFilesTest, DiscardAllRemovesTheTemporariesOfEverySet) {
  OutputFiles a, b;
  a.add(path("a.json"), "--json");
  b.add(path("b.json"), "--json");
  EXPECT_EQ(listing().size(), 2u);
  OutputFiles::discardAll();
  EXPECT_TRUE(listing().empty());
  EXPECT_EQ(a.size(), 0u);
  EXPECT_NO_THROW(a.commit());
  EXPECT_TRUE(listing().empty());
}

TEST_F(OutputFilesTest, BadPathsAreRefusedWhenAddedNamingTheOption) {
  OutputFiles out;
  EXPECT_THAT(errorOf([&] { out.add(path("missing/x.json"), "--json"); }),
              AllOf(HasSubstr("--json"), HasSubstr("missing/x.json"), HasSubstr("does not exist")));
  fs::create_directories(path("sub"));
  EXPECT_THAT(errorOf([&] { out.add(path("sub"), "--png"); }), HasSubstr("is a directory"));
  EXPECT_THAT(errorOf([&] { out.add(path("sub/"), "--png"); }), HasSubstr("not a folder"));
  EXPECT_THAT(errorOf([&] { out.add("", "--svg"); }), HasSubstr("--svg: expected a name"));
  std::ofstream(path("file")) << "x";
  EXPECT_THAT(errorOf([&] { out.add(path("file/x.json"), "--json"); }), HasSubstr("not a folder"));
  out.add(path("a.json"), "--json");
  EXPECT_THAT(errorOf([&] { out.add(path("./a.json"), "--svg"); }), HasSubstr("two outputs"));
  fs::permissions(path("sub"), fs::perms::owner_read | fs::perms::owner_exec);
  if (::geteuid() != 0) {  // root writes anywhere
    EXPECT_THAT(errorOf([&] { out.add(path("sub/x.json"), "--json"); }),
                HasSubstr("cannot write in the folder"));
  }
  fs::permissions(path("sub"), fs::perms::owner_all);
}

TEST_F(OutputFilesTest, FoldersAppearWholeOrNotAtAll) {
  const std::string frames = path("frames");
  {
    OutputFiles out;
    out.addFolder(frames, "--frames");
    std::ofstream(fs::path(out.temporary(frames)) / "f1.png") << "1";
    // Not committed: no folder, no temporary.
  }
  EXPECT_TRUE(listing().empty());
  {
    OutputFiles out;
    out.addFolder(frames + "/", "--frames");
    std::ofstream(fs::path(out.temporary(frames)) / "f1.png") << "1";
    out.commit();
  }
  EXPECT_EQ(contents(frames + "/f1.png"), "1");
  // Into an existing folder: same names replaced, others kept.
  std::ofstream(frames + "/keep.txt") << "k";
  {
    OutputFiles out;
    out.addFolder(frames, "--frames");
    std::ofstream(fs::path(out.temporary(frames)) / "f1.png") << "2";
    out.commit();
  }
  EXPECT_EQ(contents(frames + "/f1.png"), "2");
  EXPECT_EQ(contents(frames + "/keep.txt"), "k");
  EXPECT_EQ(listing(), std::vector<std::string>{"frames"});
  std::ofstream(path("plain")) << "x";
  OutputFiles out;
  EXPECT_THAT(errorOf([&] { out.addFolder(path("plain"), "--out"); }), HasSubstr("is a file"));
}

// A link is followed: the file it points to is replaced, the link stays a link. A device
// (/dev/null here, as /dev/stdout would be) is written in place, never renamed onto.
TEST_F(OutputFilesTest, LinksAreFollowedAndDevicesWrittenInPlace) {
  fs::create_directories(path("real"));
  std::ofstream(path("real/out.json")) << "old";
  fs::create_symlink(path("real/out.json"), path("link.json"));
  {
    OutputFiles out;
    out.add(path("link.json"), "--json");
    out.add("/dev/null", "--svg");
    out.write(path("link.json"), "new");
    out.write("/dev/null", "discarded");
    out.commit();
  }
  EXPECT_TRUE(fs::is_symlink(path("link.json")));
  EXPECT_EQ(contents(path("real/out.json")), "new");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_EQ(listing(), (std::vector<std::string>{"link.json", "real"}));
}

TEST_F(OutputFilesTest, AnInputIsNeverAnOutput) {
  std::ofstream(path("scene.yaml")) << "version: 1";
  OutputFiles out;
  out.add(path("./scene.yaml"), "--svg");
  EXPECT_THAT(errorOf([&] { out.refuseInput(path("scene.yaml"), "the scene"); }),
              HasSubstr("is the scene (an input)"));
  EXPECT_NO_THROW(out.refuseInput(path("other.yaml"), "the plan"));  // missing: no clash
}

}  // namespace
}  // namespace viscon

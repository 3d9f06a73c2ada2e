// OutputFolder (scc generate): files inside the user's folder are admitted, anything that leads
// out of it, through "..", a linked folder or a linked file, is not, and the per-folder cache
// does not let a file-level link through.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "scc/support/OutputFolder.h"

namespace scc {
namespace {
namespace fs = std::filesystem;

class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    base_ = fs::temp_directory_path() / ("scc-output-folder-test-" + std::to_string(::getpid()));
    fs::remove_all(base_);
    fs::create_directories(base_ / "out" / "Group");
    fs::create_directories(base_ / "elsewhere");
  }
  void TearDown() override { fs::remove_all(base_); }

  fs::path base_;
};

TEST_F(OutputFolderTest, AdmitsFilesBelowTheRootThatDoNotExistYet) {
  OutputFolder out(base_ / "out");
  EXPECT_TRUE(out.admits(base_ / "out" / "Group" / "A.generated.h"));
  EXPECT_TRUE(out.admits(base_ / "out" / "NewGroup" / "B.generated.h"));
  EXPECT_TRUE(out.admits(base_ / "out" / "top.txt"));
}

TEST_F(OutputFolderTest, RefusesDotDotOutOfTheRoot) {
  OutputFolder out(base_ / "out");
  EXPECT_FALSE(out.admits(base_ / "out" / ".." / "elsewhere" / "A.h"));
  EXPECT_FALSE(out.admits(base_ / "out" / "Group" / ".." / ".." / "A.h"));
  EXPECT_FALSE(out.admits(base_ / "out" / ".."));
}

TEST_F(OutputFolderTest, RefusesAFolderThatIsALinkOut) {
  fs::create_directory_symlink(base_ / "elsewhere", base_ / "out" / "Linked");
  OutputFolder out(base_ / "out");
  EXPECT_FALSE(out.admits(base_ / "out" / "Linked" / "A.generated.h"));
  EXPECT_FALSE(out.admits(base_ / "out" / "Linked" / "B.generated.h"));  // cached the same
  EXPECT_TRUE(out.admits(base_ / "out" / "Group" / "A.generated.h"));
}

TEST_F(OutputFolderTest, RefusesALinkedFileInAFolderItAlreadyAdmitted) {
  OutputFolder out(base_ / "out");
  ASSERT_TRUE(out.admits(base_ / "out" / "Group" / "A.generated.h"));  // the folder is cached
  std::ofstream(base_ / "elsewhere" / "victim.h") << "keep";
  fs::create_symlink(base_ / "elsewhere" / "victim.h", base_ / "out" / "Group" / "B.generated.h");
  EXPECT_FALSE(out.admits(base_ / "out" / "Group" / "B.generated.h"));
  // A link that stays inside the root is fine.
  std::ofstream(base_ / "out" / "Group" / "real.h") << "x";
  fs::create_symlink("real.h", base_ / "out" / "Group" / "C.generated.h");
  EXPECT_TRUE(out.admits(base_ / "out" / "Group" / "C.generated.h"));
}

TEST_F(OutputFolderTest, ARelativeRootWorksFromTheCurrentFolder) {
  fs::path saved = fs::current_path();
  fs::current_path(base_);
  OutputFolder out("out");
  EXPECT_TRUE(out.admits(fs::path("out") / "Group" / "A.h"));
  EXPECT_FALSE(out.admits(fs::path("out") / ".." / "A.h"));
  fs::current_path(saved);
}

}  // namespace
}  // namespace scc

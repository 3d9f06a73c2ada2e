// writeFileIfChanged (scc format, scc generate): what the user made of a file survives a rewrite.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "scc/support/Files.h"

namespace scc {
namespace {
namespace fs = std::filesystem;

class WriteFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("scc-files-test-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static void write(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
  }

  fs::path dir_;
};

TEST_F(WriteFileTest, ASymlinkStaysASymlinkAndItsTargetIsRewritten) {
  write(dir_ / "real.xml", "old");
  fs::create_symlink("real.xml", dir_ / "link.xml");
  std::string error;
  bool wrote = false;
  ASSERT_TRUE(writeFileIfChanged(dir_ / "link.xml", "new", error, &wrote)) << error;
  EXPECT_TRUE(wrote);
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.xml"));
  EXPECT_EQ(read(dir_ / "real.xml"), "new");
}

TEST_F(WriteFileTest, PermissionsAreKept) {
  write(dir_ / "state.xml", "old");
  fs::permissions(dir_ / "state.xml",
                  fs::perms::owner_read | fs::perms::owner_write | fs::perms::owner_exec);
  std::string error;
  ASSERT_TRUE(writeFileIfChanged(dir_ / "state.xml", "new", error)) << error;
  EXPECT_EQ(fs::status(dir_ / "state.xml").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::owner_exec);
  EXPECT_EQ(read(dir_ / "state.xml"), "new");
}

TEST_F(WriteFileTest, AnUnchangedFileIsNotTouchedAndNoTemporaryIsLeft) {
  write(dir_ / "same.xml", "text");
  auto before = fs::last_write_time(dir_ / "same.xml");
  std::string error;
  bool wrote = true;
  ASSERT_TRUE(writeFileIfChanged(dir_ / "same.xml", "text", error, &wrote)) << error;
  EXPECT_FALSE(wrote);
  EXPECT_EQ(fs::last_write_time(dir_ / "same.xml"), before);
  ASSERT_TRUE(writeFileIfChanged(dir_ / "other.xml", "x", error)) << error;
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_))
    ++files;
  EXPECT_EQ(files, 2) << "a temporary file was left behind";
}

}  // namespace
}  // namespace scc

// writeFileIfChanged (scc format, scc generate): what the user made of a file survives a rewrite.
// replaceFile (under it, and scc deploy's descriptor): a symlink is replaced, never written
// through.
#include <gtest/gtest.h>
#include <sys/stat.h>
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

TEST_F(WriteFileTest, ReplaceFileReplacesASymlinkInsteadOfWritingThroughIt) {
  write(dir_ / "elsewhere", "theirs");
  fs::create_symlink(dir_ / "elsewhere", dir_ / "app.xml");
  std::string error;
  ASSERT_TRUE(
      replaceFile(dir_ / "app.xml", "ours", fs::perms::owner_read | fs::perms::owner_write, error))
      << error;
  EXPECT_FALSE(fs::is_symlink(dir_ / "app.xml"));
  EXPECT_EQ(read(dir_ / "app.xml"), "ours");
  EXPECT_EQ(read(dir_ / "elsewhere"), "theirs");
  EXPECT_EQ(fs::status(dir_ / "app.xml").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
}

TEST_F(WriteFileTest, ANewFileGetsThePermissionsOfTheUmaskNotMkstempsPrivateOnes) {
  mode_t old = ::umask(022);
  std::string error;
  bool ok = writeFileIfChanged(dir_ / "new.xml", "x", error);
  ::umask(old);
  ASSERT_TRUE(ok) << error;
  EXPECT_EQ(fs::status(dir_ / "new.xml").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                fs::perms::others_read)
      << "a new file is made as any other (0666 less the umask), not mkstemp's 0600";
}

TEST_F(WriteFileTest, ReplaceFileInAFolderThatIsNotThereSaysSo) {
  std::string error;
  EXPECT_FALSE(replaceFile(dir_ / "no" / "app.xml", "x", std::nullopt, error));
  EXPECT_NE(error.find("cannot write in"), std::string::npos) << error;
}

}  // namespace
}  // namespace scc

#include "pipeline/core/file_io.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace bifurc {
namespace {

namespace fs = std::filesystem;

class FileIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("bifurc_file_io_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "file.txt") << "text\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// Every kind of path a reader can be handed, asked without an exception escaping.
TEST_F(FileIo, CheckRegularFileNamesWhatStandsInTheWay) {
  const FileProblem file = CheckRegularFile((dir_ / "file.txt").string());
  EXPECT_FALSE(file);
  EXPECT_EQ(file.reason, "");

  fs::create_symlink(dir_ / "file.txt", dir_ / "link.txt");
  EXPECT_FALSE(CheckRegularFile((dir_ / "link.txt").string())) << "a link to a file is read through";

  for (const fs::path& absent : {dir_ / "none.txt", dir_ / "none" / "a.txt", dir_ / "file.txt" / "a.txt", fs::path()}) {
    const FileProblem p = CheckRegularFile(absent.string());
    EXPECT_TRUE(p.missing) << absent;
    EXPECT_EQ(p.reason, "file missing") << absent;
  }
  fs::create_symlink(dir_ / "gone.txt", dir_ / "dangling.txt");
  EXPECT_TRUE(CheckRegularFile((dir_ / "dangling.txt").string()).missing);

  const FileProblem folder = CheckRegularFile(dir_.string());
  EXPECT_FALSE(folder.missing);
  EXPECT_EQ(folder.reason, "is a directory, not a file");

  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  EXPECT_EQ(CheckRegularFile((dir_ / "fifo").string()).reason, "not a regular file (a FIFO, socket or device)");
  EXPECT_EQ(CheckRegularFile("/dev/null").reason, "not a regular file (a FIFO, socket or device)");

  // Names the system refuses: one component longer than NAME_MAX, a whole path beyond PATH_MAX.
  for (const std::string& refused : {(dir_ / std::string(300, 'x')).string(), std::string(5000, 'x'),
                                     dir_.string() + "/" + std::string(5000, 'y')}) {
    const FileProblem p = CheckRegularFile(refused);
    EXPECT_FALSE(p.missing);
    EXPECT_EQ(p.reason, "File name too long");
  }
}

}  // namespace
}  // namespace bifurc

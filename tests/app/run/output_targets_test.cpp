// Where write_file_atomically puts its bytes (render/file_target.h): a regular file is
// replaced whole or not at all, a device or FIFO is written into and stays what it was, a
// folder is refused, and every write error names the path (issue 13).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <csignal>

#include "app/sys/atomic_file.h"
#include "tests/app/support/run_test_support.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

std::string write_error(const fs::path& path, const std::string& bytes) {
  try {
    write_file_atomically(path, bytes);
  } catch (const OutputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "written";
  return "";
}

bool is_char_device(const fs::path& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
}

int files_in(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

// A full disk, in-process: RLIMIT_FSIZE makes write() fail with EFBIG past the limit (with
// SIGXFSZ ignored), as ENOSPC would on a full file system.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    ::getrlimit(RLIMIT_FSIZE, &saved_);
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit = saved_;
    limit.rlim_cur = bytes;
    ::setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit saved_{};
  void (*old_handler_)(int) = nullptr;
};

TEST(OutputTargets, AFailedWriteLeavesThePreviousFileAndNoTemporary) {
  ScratchDir dir;
  const fs::path file = dir.path() / "summary.json";
  write_file_atomically(file, "previous, complete");
  std::string why;
  {
    const FileSizeLimit limit(1000);
    why = write_error(file, std::string(5000, 'x'));
  }
  EXPECT_EQ(why.find("cannot write " + file.string() + ": File too large"), 0u) << why;
  EXPECT_EQ(test::read_text(file), "previous, complete");
  EXPECT_EQ(files_in(dir.path()), 1);  // no temporary left
}

TEST(OutputTargets, ASymlinkStaysALinkAndItsFileIsReplaced) {
  ScratchDir dir;
  const fs::path real = dir.write("real.txt", "old");
  const fs::path link = dir.path() / "link.txt";
  fs::create_symlink(real, link);
  write_file_atomically(link, "new");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(test::read_text(real), "new");
  // a dangling link creates the file it names, as a shell redirection would
  const fs::path dangling = dir.path() / "dangling";
  fs::create_symlink(dir.path() / "made.txt", dangling);
  write_file_atomically(dangling, "made");
  EXPECT_EQ(test::read_text(dir.path() / "made.txt"), "made");
  // a loop is an error, not a hang
  fs::create_symlink(dir.path() / "b", dir.path() / "a");
  fs::create_symlink(dir.path() / "a", dir.path() / "b");
  EXPECT_NE(write_error(dir.path() / "a", "x").find("more than 40 symbolic links"),
            std::string::npos);
}

TEST(OutputTargets, AFolderIsRefused) {
  ScratchDir dir;
  fs::create_directory(dir.path() / "summary.json");
  EXPECT_NE(write_error(dir.path() / "summary.json", "{}").find("it is a folder"),
            std::string::npos);
  EXPECT_TRUE(fs::is_directory(dir.path() / "summary.json"));
}

TEST(OutputTargets, AFifoNobodyReadsIsAnErrorNotAWait) {
  ScratchDir dir;
  const fs::path fifo = dir.path() / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  EXPECT_NE(write_error(fifo, "x").find("no process is reading this FIFO"), std::string::npos);
  EXPECT_FALSE(fs::is_regular_file(fifo));
}

// Device nodes with the numbers of /dev/null (1, 3) and /dev/full (1, 7), made in the test's
// folder so that a regression cannot replace the real ones; mknod needs root.
TEST(OutputTargets, ADeviceIsWrittenIntoAndStaysADevice) {
  ScratchDir dir;
  const fs::path null = dir.path() / "null", full = dir.path() / "full";
  if (::mknod(null.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) GTEST_SKIP() << "mknod needs root";
  ASSERT_EQ(::mknod(full.c_str(), S_IFCHR | 0666, makedev(1, 7)), 0);
  write_file_atomically(null, "discarded");
  EXPECT_TRUE(is_char_device(null));
  EXPECT_EQ(write_error(full, "x"), "cannot write " + full.string() + ": No space left on device");
  EXPECT_TRUE(is_char_device(full));
  // through a symbolic link too
  fs::create_symlink(full, dir.path() / "to_full");
  EXPECT_NE(write_error(dir.path() / "to_full", "x").find("No space left on device"),
            std::string::npos);
  EXPECT_TRUE(fs::is_symlink(dir.path() / "to_full"));
  EXPECT_EQ(files_in(dir.path()), 3);
}

}  // namespace
}  // namespace rockfrac::app

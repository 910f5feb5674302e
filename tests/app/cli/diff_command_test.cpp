#include "app/cli/diff_command.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <fstream>
#include <string>
#include <vector>

#include "render/png_io.h"
#include "tests/render/render_test_files.h"

namespace rockfrac::app {
using namespace rockfrac::render;
namespace {

struct CommandResult {
  int status = -1;
  std::string out, err;
};

CommandResult run(std::vector<std::string> args) {
  args.insert(args.begin(), "diff");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  CommandResult result;
  result.status = diff_command(static_cast<int>(argv.size()), argv.data());
  result.out = testing::internal::GetCapturedStdout();
  result.err = testing::internal::GetCapturedStderr();
  return result;
}

class DiffCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = test::scratch_folder();
    Image image(10, 10);
    for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = 100;
    write_png(path("a.png"), image);
    write_png(path("same.png"), image);
    image.set_pixel(4, 7, {100, 107, 100});  // one pixel, 7 levels in one channel
    write_png(path("one_pixel.png"), image);
    write_png(path("small.png"), Image(9, 10));
    std::ofstream(path("text.png")) << "hello";
  }
  std::string path(const std::string& name) const { return (folder_ / name).string(); }
  std::filesystem::path folder_;
};

TEST_F(DiffCommand, IdenticalImagesExitZero) {
  const CommandResult r = run({path("a.png"), path("same.png")});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("max channel difference 0"), std::string::npos) << r.out;
}

// One pixel off by 7 levels: 1 at the default tolerance and at 6, 0 at tolerance 7 or when
// 1 % of the pixels (1 of 100) may differ.
TEST_F(DiffCommand, OneChangedPixelBeyondToleranceExitsOne) {
  CommandResult r = run({path("a.png"), path("one_pixel.png")});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("differing pixels 1 of 100"), std::string::npos) << r.out;
  EXPECT_EQ(run({path("a.png"), path("one_pixel.png"), "--tolerance", "6"}).status, 1);
  EXPECT_EQ(run({path("a.png"), path("one_pixel.png"), "--tolerance", "7"}).status, 0);
  EXPECT_EQ(run({path("a.png"), path("one_pixel.png"), "--max-fraction", "0.01"}).status, 0);
}

TEST_F(DiffCommand, WritesTheDiffImage) {
  const CommandResult r =
      run({path("a.png"), path("one_pixel.png"), "--diff-image", path("d.png")});
  EXPECT_EQ(r.status, 1);
  EXPECT_GT(read_png(path("d.png")).pixel(4, 7).r, 90);
}

TEST_F(DiffCommand, BadInputExitsTwoNamingTheFile) {
  CommandResult r = run({path("a.png"), path("nope.png")});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("nope.png: no such file"), std::string::npos) << r.err;
  r = run({path("text.png"), path("a.png")});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("text.png: not a readable PNG"), std::string::npos) << r.err;
  r = run({path("a.png"), path("small.png")});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("small.png is 9 x 10"), std::string::npos) << r.err;
  EXPECT_EQ(run({path("a.png")}).status, 2);
  EXPECT_EQ(run({path("a.png"), path("a.png"), "--tolerance", "x"}).status, 2);
  EXPECT_EQ(run({path("a.png"), path("a.png"), "--max-fraction", "2"}).status, 2);
  EXPECT_EQ(run({path("a.png"), path("a.png"), "--frobnicate"}).status, 2);
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A copy of a.png cut before its IEND chunk used to compare as a match (exit 0).
TEST_F(DiffCommand, APngWithoutIendIsBadInputNotAMatch) {
  const std::string bytes = bytes_of(path("a.png"));
  std::ofstream(path("cut.png"), std::ios::binary) << bytes.substr(0, bytes.size() - 12);
  const CommandResult r = run({path("a.png"), path("cut.png")});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("cut.png: truncated PNG"), std::string::npos) << r.err;
}

// As root, `--diff-image /dev/full` replaced the device node with a regular file. A private
// node with /dev/full's numbers (1, 7) stands in for it, so a regression cannot clobber the
// real one; mknod needs root (CAP_MKNOD), so the test is skipped otherwise.
TEST_F(DiffCommand, AFullDeviceAsDiffImageIsAWriteErrorAndStaysADevice) {
  const std::string full = path("full");
  if (::mknod(full.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0) GTEST_SKIP() << "mknod needs root";
  const CommandResult r = run({path("a.png"), path("one_pixel.png"), "--diff-image", full});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("cannot write " + full + ": No space left on device"), std::string::npos)
      << r.err;
  struct stat st {};
  ASSERT_EQ(::lstat(full.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "the device node was replaced";
  // /dev/null (1, 3) accepts the image: written into, not renamed over
  const std::string null = path("null");
  ASSERT_EQ(::mknod(null.c_str(), S_IFCHR | 0666, makedev(1, 3)), 0);
  EXPECT_EQ(run({path("a.png"), path("one_pixel.png"), "--diff-image", null}).status, 1);
  ASSERT_EQ(::lstat(null.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST_F(DiffCommand, AFolderOrAnUnreadFifoAsDiffImageIsRefused) {
  CommandResult r = run({path("a.png"), path("one_pixel.png"), "--diff-image", folder_.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("it is a folder"), std::string::npos) << r.err;
  const std::string fifo = path("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  r = run({path("a.png"), path("one_pixel.png"), "--diff-image", fifo});  // returns at once
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no process is reading this FIFO"), std::string::npos) << r.err;
}

TEST_F(DiffCommand, HelpExitsZero) {
  const CommandResult r = run({"--help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("usage: rockfrac diff"), std::string::npos);
}

}  // namespace
}  // namespace rockfrac::app

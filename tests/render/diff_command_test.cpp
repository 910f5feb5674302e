#include "render/diff_command.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "render/png_io.h"
#include "tests/render/render_test_files.h"

namespace rockfrac::render {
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

TEST_F(DiffCommand, HelpExitsZero) {
  const CommandResult r = run({"--help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("usage: rockfrac diff"), std::string::npos);
}

}  // namespace
}  // namespace rockfrac::render

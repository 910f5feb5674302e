// AnimationStream (app/run/animation_stream.h) with a stand-in for ffmpeg that copies its
// standard input into each of its outputs: every field's encoder gets its frames in frame order
// whatever order they come in; only a stream that got exactly frames 0 .. N-1 renames its
// files; a gap, a frame given twice, an encoder that fails, an interrupt or the end of the
// stream before finish() leave no animation and no temporary file.
#include "app/run/animation_stream.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "app/sys/atomic_file.h"
#include "tests/app/support/run_test_support.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

// Copies its stdin into every output (the argument after `-f FORMAT`, when FORMAT is not
// followed by another option), after `before` (shell commands), and exits with `code`.
fs::path fake_encoder(const ScratchDir& dir, const std::string& before = "", int code = 0) {
  const std::string script =
      "#!/bin/sh\n"
      "input=$(mktemp)\n"
      "cat > \"$input\"\n" +
      before +
      "\nprevious=; last=\n"
      "for a; do\n"
      "  if [ \"$previous\" = -f ]; then\n"
      "    case \"$a\" in -*) ;; *) cp \"$input\" \"$a\" ;; esac\n"
      "  fi\n"
      "  previous=$last; last=$a\n"
      "done\n"
      "rm -f \"$input\"\n"
      "exit " +
      std::to_string(code) + "\n";
  const fs::path file = dir.write("fake-ffmpeg", script);
  fs::permissions(file, fs::perms::owner_all);
  return file;
}

std::string png(const std::string& field, int frame) {
  return "<" + field + std::to_string(frame) + ">";
}

class AnimationStreamTest : public ::testing::Test {
 protected:
  std::unique_ptr<AnimationStream> start(const fs::path& encoder) {
    return AnimationStream::start(dir_.path(), fields_, 15, encoder.string());
  }
  std::vector<std::string> temporaries() const { return test::temporary_files(dir_.path()); }
  ScratchDir dir_;
  const std::vector<std::string> fields_ = {"damage", "mineral"};
};

TEST_F(AnimationStreamTest, FeedsEachEncoderItsFramesInOrderAndRenamesWhenWhole) {
  auto stream = start(fake_encoder(dir_));
  ASSERT_TRUE(stream);
  EXPECT_TRUE(stream->encodes(fields_, 15));
  EXPECT_FALSE(stream->encodes({"damage"}, 15));
  // out of order and from two threads, as the frame writer's pool may hand them on
  std::thread other([&] {
    for (int k : {2, 0, 1}) stream->add(1, k, png("mineral", k));
  });
  for (int k : {1, 2, 0}) stream->add(0, k, png("damage", k));
  other.join();
  const std::optional<AnimationResult> result = stream->finish(3, [] { return false; });
  ASSERT_TRUE(result);
  EXPECT_TRUE(result->note.empty()) << result->note;
  EXPECT_EQ(result->written,
            (std::vector<std::string>{"animation.mp4", "animation.gif", "animation_mineral.mp4"}));
  EXPECT_EQ(test::read_text(dir_.path() / "animation.mp4"), "<damage0><damage1><damage2>");
  EXPECT_EQ(test::read_text(dir_.path() / "animation.gif"), "<damage0><damage1><damage2>");
  EXPECT_EQ(test::read_text(dir_.path() / "animation_mineral.mp4"),
            "<mineral0><mineral1><mineral2>");
  EXPECT_TRUE(temporaries().empty());
}

TEST_F(AnimationStreamTest, AGapAFrameTwiceOrTooFewFramesGiveNoAnimation) {
  struct Case {
    const char* name;
    std::vector<int> frames;  // added to both fields
    std::int64_t total;
  };
  for (const Case& c : {Case{"gap", {0, 2}, 3}, Case{"twice", {0, 1, 1, 2}, 3},
                        Case{"short", {0, 1}, 3}, Case{"one frame", {0}, 1}}) {
    auto stream = start(fake_encoder(dir_));
    ASSERT_TRUE(stream);
    for (int k : c.frames)
      for (std::size_t f = 0; f < fields_.size(); ++f) stream->add(f, k, png(fields_[f], k));
    EXPECT_FALSE(stream->finish(c.total, [] { return false; })) << c.name;
    EXPECT_FALSE(fs::exists(dir_.path() / "animation.mp4")) << c.name;
    EXPECT_FALSE(fs::exists(dir_.path() / "animation_mineral.mp4")) << c.name;
    EXPECT_TRUE(temporaries().empty()) << c.name;
  }
}

TEST_F(AnimationStreamTest, AnEncoderThatFailsGivesNoAnimation) {
  auto stream = start(fake_encoder(dir_, "", 1));
  ASSERT_TRUE(stream);
  for (int k : {0, 1})
    for (std::size_t f = 0; f < fields_.size(); ++f) stream->add(f, k, png(fields_[f], k));
  EXPECT_FALSE(stream->finish(2, [] { return false; }));
  EXPECT_FALSE(fs::exists(dir_.path() / "animation.mp4"));
  EXPECT_TRUE(temporaries().empty());
}

// The stream dropped before finish() (an interrupted or failed run): the encoders are killed
// at once, even one that never reads its input, and their temporaries removed.
TEST_F(AnimationStreamTest, EndingWithoutFinishKillsTheEncodersAndLeavesNothing) {
  const fs::path hangs = dir_.write("hangs", "#!/bin/sh\nfor a; do :; done\nsleep 30\n");
  fs::permissions(hangs, fs::perms::owner_all);
  const auto t0 = std::chrono::steady_clock::now();
  {
    auto stream = start(hangs);
    ASSERT_TRUE(stream);
    for (int k = 0; k < 40; ++k) stream->add(0, k, std::string(10000, 'x'));  // fills the pipe
    dir_.write(fs::path(temporary_path(dir_.path() / "animation.mp4")).filename().string(),
               "partial");
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 20.0);
  EXPECT_TRUE(temporaries().empty());
  EXPECT_FALSE(fs::exists(dir_.path() / "animation.mp4"));
}

TEST_F(AnimationStreamTest, AnInterruptWhileFinishingKillsTheEncoders) {
  auto stream = start(fake_encoder(dir_, "sleep 30"));
  ASSERT_TRUE(stream);
  for (int k : {0, 1})
    for (std::size_t f = 0; f < fields_.size(); ++f) stream->add(f, k, png(fields_[f], k));
  int asked = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const std::optional<AnimationResult> result = stream->finish(2, [&] { return ++asked > 10; });
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 20.0);
  ASSERT_TRUE(result);
  EXPECT_TRUE(result->interrupted);
  EXPECT_TRUE(result->written.empty());
  EXPECT_FALSE(fs::exists(dir_.path() / "animation.mp4"));
  EXPECT_TRUE(temporaries().empty());
}

TEST_F(AnimationStreamTest, NoEncoderNoStream) {
  EXPECT_FALSE(AnimationStream::start(dir_.path(), fields_, 15, ""));
  EXPECT_FALSE(AnimationStream::start(dir_.path(), fields_, 15, "rockfrac-no-such-ffmpeg"));
  EXPECT_TRUE(temporaries().empty());
}

}  // namespace
}  // namespace rockfrac::app

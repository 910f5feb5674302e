// checkpoint.bin as bytes (app/run/checkpoint.h): the format 4 header and its crc32 catch every
// flipped byte and every truncation, and each field is checked before use, so a corrupt file
// is refused with CheckpointError naming the field, never resumed (issue 13).
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "app/run/checkpoint.h"
#include "tests/app/support/test_support.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

constexpr std::size_t kHeaderBytes = 38;  // "rockfrac run checkpoint 4\n", size, crc32

// A small, valid checkpoint: 3 particles, 2 curve rows, one VTK file.
RunCheckpoint small_checkpoint() {
  RunCheckpoint c;
  c.version = "rockfrac test";
  c.scenario_file = "disc.toml";
  c.config_toml = "[scenario]\nname = \"x\"\n";
  c.specimen_hash = 0x1234;
  c.next_frame = 2;
  c.wall_seconds = 1.5;
  c.sessions = 1;
  c.tracker.peak.force = 2e5;
  c.tracker.peak.step = 4;
  c.tracker.first_crack = {true, 1e-6, 1e-4, 1e5, 5, 2};
  c.tracker.first_gap = {true, 1.5e-6, 1.5e-4, 1.2e5, 6, 7};
  c.tracker.onset = {true, 0.5e-6, 0.5e-4, 0.6e5, 3, 2, 25e-3, 50.2e-3, 0.0125};
  c.tracker.balance = {3e3, 2e3};
  c.tracker.stop = StopReason::interrupted;
  c.state.resize(3);
  c.state.time = 2e-6;
  c.state.step = 6;
  c.state.x = {1e-3, 2e-3, 3e-3};
  c.state.rho = {2600, 2610, 2590};
  c.state.damage = {0, 0.5, 1};
  CurveRow row;
  row.time = 1e-6;
  row.step = 3;
  row.damaged_fraction = 0.25;
  c.curves = {row, row};
  c.curves[1].time = 2e-6;
  c.curves[1].step = 6;
  c.vtk_files = {{0.0, "vtk/state_00000.vtu"}};
  return c;
}

// The message of the CheckpointError decode_checkpoint throws; fails the test when it accepts.
std::string rejection(const std::string& bytes) {
  try {
    decode_checkpoint(bytes);
  } catch (const CheckpointError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return "";
}

std::string rejection(const RunCheckpoint& c) { return rejection(encode_checkpoint(c)); }

// The header's crc32 recomputed after the payload was edited (a deliberate forgery).
void reseal(std::string& bytes) {
  const std::string_view payload = std::string_view(bytes).substr(kHeaderBytes);
  const auto crc = static_cast<std::uint32_t>(
      crc32_z(0, reinterpret_cast<const unsigned char*>(payload.data()), payload.size()));
  std::memcpy(bytes.data() + kHeaderBytes - 4, &crc, sizeof crc);
}

TEST(CheckpointFile, RoundTripsEveryRecord) {
  const RunCheckpoint c = small_checkpoint();
  const RunCheckpoint r = decode_checkpoint(encode_checkpoint(c));
  EXPECT_EQ(r.config_toml, c.config_toml);
  EXPECT_EQ(r.tracker, c.tracker);
  EXPECT_EQ(r.curves, c.curves);
  EXPECT_EQ(r.vtk_files, c.vtk_files);
  EXPECT_EQ(state_hash(r.state), state_hash(c.state));
  EXPECT_EQ(encode_checkpoint(c).substr(0, 26), "rockfrac run checkpoint 4\n");
}

// Every byte of the file, flipped in all its bits or in its lowest bit: each is refused (the
// crc32 sees any change of up to 32 consecutive bits; the header's own fields are checked
// against the file).
TEST(CheckpointFile, EveryFlippedByteIsRefused) {
  const std::string good = encode_checkpoint(small_checkpoint());
  ASSERT_GT(good.size(), 600u);
  int refused = 0;
  for (std::size_t at = 0; at < good.size(); ++at)
    for (const unsigned char mask : {0xff, 0x01}) {
      std::string bad = good;
      bad[at] = static_cast<char>(bad[at] ^ mask);
      try {
        decode_checkpoint(bad);
        ADD_FAILURE() << "byte " << at << " ^ " << int{mask} << " accepted";
      } catch (const CheckpointError&) {
        ++refused;
      }
    }
  EXPECT_EQ(refused, static_cast<int>(2 * good.size()));
}

TEST(CheckpointFile, EveryTruncationIsRefused) {
  const std::string good = encode_checkpoint(small_checkpoint());
  for (std::size_t n = 0; n < good.size(); ++n) {
    const std::string why = rejection(good.substr(0, n));
    EXPECT_TRUE(why.find("truncated") != std::string::npos ||
                why.find("bad magic") != std::string::npos ||
                why.find("format") != std::string::npos)
        << n << ": " << why;
  }
  EXPECT_NE(rejection(good + "x").find("trailing data"), std::string::npos);
}

TEST(CheckpointFile, AnOldFormatIsNamed) {
  std::string bytes = encode_checkpoint(small_checkpoint());
  bytes[24] = '2';
  const std::string why = rejection(bytes);
  EXPECT_NE(why.find("checkpoint format '2', this rockfrac reads format 4"), std::string::npos)
      << why;
  EXPECT_NE(rejection("rockfrac run checkpoint 2\nwhatever").find("format '2'"), std::string::npos);
  EXPECT_NE(rejection("not a checkpoint").find("bad magic"), std::string::npos);
}

// A NaN coordinate used to crash --resume (SIGSEGV); now the field and particle are named.
TEST(CheckpointFile, NonFiniteValuesAreRefused) {
  RunCheckpoint c = small_checkpoint();
  c.state.x[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(rejection(c).find("field x, particle 1: nan"), std::string::npos) << rejection(c);
  c = small_checkpoint();
  c.state.rate_e[2] = std::numeric_limits<double>::infinity();
  EXPECT_NE(rejection(c).find("field rate_e, particle 2: inf"), std::string::npos);
  c = small_checkpoint();
  c.state.platen_y[1] = std::nan("");
  EXPECT_NE(rejection(c).find("platen_y[1]"), std::string::npos);
  c = small_checkpoint();
  c.curves[0].force_top = std::nan("");
  EXPECT_NE(rejection(c).find("a curve row: nan is not finite"), std::string::npos);
  c = small_checkpoint();
  c.tracker.peak.stress = -std::numeric_limits<double>::infinity();
  EXPECT_NE(rejection(c).find("the peak record: -inf is not finite"), std::string::npos);
}

TEST(CheckpointFile, ValuesOutsideTheirRangesAreRefused) {
  const std::pair<void (*)(RunCheckpoint&), const char*> cases[] = {
      {[](RunCheckpoint& c) { c.state.damage[0] = 1.5; }, "field damage, particle 0: 1.5"},
      {[](RunCheckpoint& c) { c.state.damage[2] = -0.1; }, "field damage, particle 2"},
      {[](RunCheckpoint& c) { c.state.rho[1] = 0.0; }, "field rho, particle 1: 0 (must be > 0)"},
      {[](RunCheckpoint& c) { c.state.plastic_strain[0] = -1; }, "field plastic_strain"},
      {[](RunCheckpoint& c) { c.state.time = -1e-6; }, "time = -9.9999999999999995e-07"},
      {[](RunCheckpoint& c) { c.state.step = -3; }, "step = -3"},
      {[](RunCheckpoint& c) { c.curves[1].step = 7; }, "row 1: step 7"},
      {[](RunCheckpoint& c) { c.curves[1].step = 2; }, "row 1: step 2 not in order"},
      {[](RunCheckpoint& c) { c.curves[0].time = 3e-6; }, "row 0: time"},
      {[](RunCheckpoint& c) { c.curves[0].any_damage_fraction = 2; }, "damage fraction 2"},
      {[](RunCheckpoint& c) { c.tracker.peak.step = 7; }, "the peak record: step 7"},
      {[](RunCheckpoint& c) { c.tracker.first_crack.particles = 4; }, "crack of 4 particles"},
      {[](RunCheckpoint& c) { c.tracker.first_gap.step = 9; }, "the gap record: step 9"},
      {[](RunCheckpoint& c) { c.tracker.onset.particles = 4; },
       "the onset record: count 4 outside [0, 3]"},
      {[](RunCheckpoint& c) { c.next_frame = -1; }, "the frame counter: -1"},
      {[](RunCheckpoint& c) { c.next_frame = 0; }, "1 files for 0 frames"},
      {[](RunCheckpoint& c) { c.sessions = 0; }, "the session count: 0"},
      {[](RunCheckpoint& c) { c.wall_seconds = -1; }, "the wall time"},
      {[](RunCheckpoint& c) { c.vtk_files[0].file = "../../etc/passwd"; }, "not a plain relative"},
      {[](RunCheckpoint& c) { c.vtk_files[0].time = 1; }, "the VTK index: time 1"},
  };
  for (const auto& [spoil, expected] : cases) {
    RunCheckpoint c = small_checkpoint();
    spoil(c);
    const std::string why = rejection(c);
    EXPECT_NE(why.find(expected), std::string::npos) << why;
  }
}

// Counts of 2^31 (particles, curve rows) are refused from the bytes that follow, before any
// vector is sized by them: the test would need 2^31 x 8 bytes per field otherwise.
TEST(CheckpointFile, HugeCountsAllocateNothing) {
  const std::string good = encode_checkpoint(small_checkpoint());
  std::string bytes = good;
  const std::size_t state = bytes.find("RFSTATE1");
  ASSERT_NE(state, std::string::npos);
  const std::uint64_t huge = std::uint64_t{1} << 31;
  std::memcpy(bytes.data() + state + 8, &huge, sizeof huge);
  reseal(bytes);
  EXPECT_NE(rejection(bytes).find("the state: truncated in field x (2147483648 "
                                  "particles announced)"),
            std::string::npos)
      << rejection(bytes);
  // the curve row count: the 8 bytes after the tracker's stop reason, "interrupted"
  bytes = good;
  const std::size_t stop = bytes.find("interrupted");
  ASSERT_NE(stop, std::string::npos);
  std::memcpy(bytes.data() + stop + 11, &huge, sizeof huge);
  reseal(bytes);
  EXPECT_NE(rejection(bytes).find("the curve row count: 2147483648 records announced"),
            std::string::npos)
      << rejection(bytes);
}

TEST(CheckpointFile, AnUnknownStopReasonIsRefused) {
  std::string bytes = encode_checkpoint(small_checkpoint());
  const std::size_t at = bytes.find("interrupted");
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, 11, "interruptee");
  reseal(bytes);
  EXPECT_NE(rejection(bytes).find("unknown reason 'interruptee'"), std::string::npos);
}

TEST(CheckpointFile, ReadingNamesTheFile) {
  ScratchDir dir;
  const fs::path file = dir.path() / "checkpoint.bin";
  write_checkpoint(file, small_checkpoint());
  EXPECT_EQ(read_checkpoint(file).next_frame, 2);
  std::string bytes = encode_checkpoint(small_checkpoint());
  bytes[100] ^= 0x10;
  dir.write("flipped.bin", bytes);
  try {
    read_checkpoint(dir.path() / "flipped.bin");
    FAIL() << "accepted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint " + (dir.path() / "flipped.bin").string() +
                                         ": the checksum: crc32 "),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_checkpoint(dir.path()), CheckpointError);  // a folder
  EXPECT_THROW(read_checkpoint(dir.path() / "none.bin"), CheckpointError);
}

}  // namespace
}  // namespace rockfrac::app

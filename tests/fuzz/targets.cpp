#include "tests/fuzz/targets.h"

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <sstream>

#include "app/config/memory_estimate.h"
#include "app/config/scenario.h"
#include "app/config/sweep.h"
#include "app/run/checkpoint.h"
#include "engine/model.h"
#include "engine/scratch.h"
#include "engine/specimen/specimen.h"
#include "engine/state.h"
#include "engine/step.h"
#include "render/image.h"
#include "render/png_io.h"

namespace rockfrac::fuzz {

namespace fs = std::filesystem;
using app::LoadedScenario;

namespace {

// The smallest loaded scenario (scenarios/fast/rectangle_fast.toml: 650 particles, elastic):
// the base of the override and checkpoint targets and the file the corpus includes.
constexpr const char* kBaseScenario = R"(schema_version = 1
[sample]
shape = "rectangle"
rectangle_width = "10 mm"
rectangle_height = "10 mm"
[polycrystal]
enabled = false
homogeneous_mineral = "feldspar"
[solver]
material = "elastic"
[loading]
test = "ucs"
strain_rate = "10 /s"
[stop]
nominal_strain = 2e-3
[output]
overlay = false
fields = ["syy"]
image_width = 64
image_height = 64
)";

void write_file(const fs::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::logic_error("fuzz work folder: cannot write " + file.string());
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string describe(const app::ConfigDiff& diff) {
  std::string text;
  for (const app::ConfigChange& c : diff.changes)
    text += (text.empty() ? "" : ", ") + c.key + " " + c.before + " -> " + c.after;
  return text;
}

// An accepted configuration must survive its own dump and reload unchanged: checkpoints
// and `rockfrac check --dump` rely on it. The memory estimate that `rockfrac check` prints
// runs on it too (it counts the particles of the lattice before anything is allocated).
void check_round_trip(const LoadedScenario& scenario, const fs::path& label) {
  app::estimate_memory(scenario.config);
  const std::string dumped = app::dump_config(scenario.config);
  LoadedScenario again;
  try {
    again = app::load_scenario_text(dumped, label.string());
  } catch (const app::ConfigError& e) {
    throw Finding(std::string("an accepted scenario's dump is rejected: ") + e.what());
  }
  const app::ConfigDiff diff = app::diff_configs(scenario.config, again.config);
  if (!diff.empty()) throw Finding("dump and reload change the configuration: " + describe(diff));
}

// Lines of the input as `--set` arguments (at most 64).
std::vector<app::Override> overrides_of(const std::string& input) {
  std::vector<app::Override> overrides;
  std::istringstream lines(input);
  std::string line;
  while (std::getline(lines, line) && overrides.size() < 64)
    overrides.push_back(app::parse_override(line));
  return overrides;
}

// PNG chunks carry a CRC-32 of their type and data; most mutations break it, and libpng
// then rejects the file before the code behind the checksum is reached. Half the PNG
// cases have their chunk CRCs recomputed so that the decoder and the size checks are
// fuzzed too.
std::string with_png_crcs_fixed(std::string png) {
  std::size_t at = 8;  // after the signature
  while (at + 12 <= png.size()) {
    const auto byte = [&](std::size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(png[i])); };
    const std::uint32_t length = byte(at) << 24 | byte(at + 1) << 16 | byte(at + 2) << 8 | byte(at + 3);
    if (length > png.size() - at - 12) break;
    const auto* data = reinterpret_cast<const Bytef*>(png.data() + at + 4);
    const uLong crc = crc32(0L, data, static_cast<uInt>(length + 4));
    const std::size_t crc_at = at + 8 + length;
    for (int i = 0; i < 4; ++i) png[crc_at + i] = static_cast<char>((crc >> (24 - 8 * i)) & 0xff);
    at = crc_at + 4;
  }
  return png;
}

// checkpoint.bin: "rockfrac run checkpoint 3\n", the payload size (uint64) and its crc32
// (uint32), host order (app/run/checkpoint.cpp), then the payload. Rewrites the size and the crc
// to match what follows; inputs too short for a header are left as they are.
std::string with_checkpoint_header_fixed(std::string bytes) {
  const std::size_t magic = bytes.find('\n');
  if (magic == std::string::npos || bytes.size() < magic + 1 + 12) return bytes;
  const std::size_t payload_at = magic + 1 + 12;
  const std::uint64_t size = bytes.size() - payload_at;
  const auto* payload = reinterpret_cast<const Bytef*>(bytes.data() + payload_at);
  const auto crc = static_cast<std::uint32_t>(crc32_z(crc32_z(0L, nullptr, 0), payload, size));
  std::memcpy(bytes.data() + magic + 1, &size, sizeof size);
  std::memcpy(bytes.data() + magic + 1 + sizeof size, &crc, sizeof crc);
  return bytes;
}

class Targets {
 public:
  explicit Targets(fs::path work) : work_(std::move(work)) {
    write_file(work_ / "base.toml", kBaseScenario);
  }

  const LoadedScenario& base() {
    if (!base_)
      base_ = std::make_unique<LoadedScenario>(
          app::load_scenario_text(kBaseScenario, (work_ / "base.toml").string()));
    return *base_;
  }

  const Model& base_model() {
    if (!model_) {
      const SimulationConfig& c = base().config.simulation;
      model_ = std::make_unique<Model>(build_model(c, build_specimen(c)));
    }
    return *model_;
  }

  void scenario(const std::string& input) const {
    const fs::path label = work_ / "fuzz.toml";
    check_round_trip(app::load_scenario_text(input, label.string()), work_ / "dumped.toml");
  }

  void sweep(const std::string& input) const {
    const fs::path file = work_ / "sweep.toml";
    write_file(file, input);
    const app::SweepPlan plan = app::load_sweep(file);
    for (const app::SweepRun& run : plan.runs) check_round_trip(run.scenario, work_ / "dumped.toml");
  }

  void overrides(const std::string& input) const {
    const fs::path label = work_ / "base.toml";
    check_round_trip(app::load_scenario_text(kBaseScenario, label.string(), overrides_of(input)),
                     work_ / "dumped.toml");
  }

  // What --resume does with a checkpoint of the fast rectangle: decode it, load its
  // configuration, check the state against the rebuilt model, and step it. Half the cases
  // go through as they are (the header's size and crc32 catch most edits); the other half
  // get a header that matches the mutated payload, so the field checks behind the checksum
  // are fuzzed too.
  void checkpoint(const std::string& input) {
    resume(input);
    resume(with_checkpoint_header_fixed(input));
  }

  void resume(const std::string& bytes) {
    app::RunCheckpoint ck = app::decode_checkpoint(bytes);
    app::load_scenario_text(ck.config_toml, "checkpoint.bin");
    const Model& model = base_model();
    if (static_cast<int>(ck.state.size()) != model.particle_count) return;
    Scratch scratch = make_scratch(model);
    step(model, ck.state, scratch);
  }

  // A checkpoint of three steps of the fast rectangle.
  std::vector<std::string> checkpoint_seeds() { return {checkpoint_bytes(valid_checkpoint())}; }

  // The same with one bad value in each of the fields issue 13 found unchecked (a NaN
  // coordinate crashed --resume).
  std::vector<std::string> bad_checkpoints() {
    const app::RunCheckpoint ck = valid_checkpoint();
    std::vector<std::string> bad_ones;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (auto [field, value] : {std::pair{&State::x, nan}, std::pair{&State::y, inf},
                                std::pair{&State::rho, -1.0}, std::pair{&State::damage, 2.0}}) {
      app::RunCheckpoint bad = ck;
      (bad.state.*field)[bad.state.size() / 2] = value;
      bad_ones.push_back(checkpoint_bytes(bad));
    }
    return bad_ones;
  }

  app::RunCheckpoint valid_checkpoint() {
    const Model& model = base_model();
    app::RunCheckpoint ck;
    ck.version = "fuzz";
    ck.scenario_file = (work_ / "base.toml").string();
    ck.config_toml = app::dump_config(base().config);
    ck.specimen_hash = specimen_hash(*model.specimen);
    ck.state = initial_state(model);
    Scratch scratch = make_scratch(model);
    for (int i = 0; i < 3; ++i) step(model, ck.state, scratch);
    return ck;
  }

  void png(const std::string& input) const {
    decode(input);
    decode(with_png_crcs_fixed(input));
  }

  static void decode(const std::string& png) {
    render::decode_png({reinterpret_cast<const unsigned char*>(png.data()), png.size()});
  }

  std::vector<std::string> png_seeds() const {
    std::vector<std::string> seeds;
    for (auto [w, h] : {std::pair{1, 1}, std::pair{7, 5}, std::pair{64, 3}}) {
      render::Image image(w, h);
      for (std::size_t i = 0; i < image.rgb.size(); ++i)
        image.rgb[i] = static_cast<std::uint8_t>(i * 37);
      const fs::path file = work_ / "seed.png";
      render::write_png(file.string(), image);
      seeds.push_back(read_file(file));
    }
    return seeds;
  }

  // Generated PNGs cut before their IEND chunk (12 bytes): issue 13 found one compared
  // as a match.
  std::vector<std::string> bad_pngs() const {
    std::vector<std::string> cut;
    for (const std::string& png : png_seeds()) cut.push_back(png.substr(0, png.size() - 12));
    return cut;
  }

 private:
  static std::string checkpoint_bytes(const app::RunCheckpoint& ck) {
    return app::encode_checkpoint(ck);
  }

  fs::path work_;
  std::unique_ptr<LoadedScenario> base_;
  std::unique_ptr<Model> model_;
};

}  // namespace

std::vector<Target> make_targets(const fs::path& work_dir) {
  auto t = std::make_shared<Targets>(work_dir);
  const auto none = [] { return std::vector<std::string>{}; };
  return {
      {"scenario", "scenario TOML text (includes resolve in the work folder, base.toml exists)",
       none, none, [t](const std::string& in) { t->scenario(in); }},
      {"sweep", "sweep TOML file (its base may be base.toml)", none, none,
       [t](const std::string& in) { t->sweep(in); }},
      {"override", "--set arguments, one a line, applied to the fast rectangle", none, none,
       [t](const std::string& in) { t->overrides(in); }},
      {"checkpoint", "checkpoint.bin as read by --resume", [t] { return t->checkpoint_seeds(); },
       [t] { return t->bad_checkpoints(); }, [t](const std::string& in) { t->checkpoint(in); }},
      {"png", "PNG files as read by rockfrac diff (raw, and with chunk CRCs fixed)",
       [t] { return t->png_seeds(); }, [t] { return t->bad_pngs(); },
       [t](const std::string& in) { t->png(in); }},
  };
}

}  // namespace rockfrac::fuzz

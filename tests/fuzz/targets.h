// The fuzz targets of rockfrac_fuzz: every reader of user or machine input, driven with
// arbitrary bytes.
//
// A target returns normally when the input is accepted and throws std::runtime_error (or a
// subclass: ConfigError, OutputError, ...) with a non-empty message when it is rejected.
// Everything else is a finding: a crash or sanitizer report, a hang, memory past the
// limit, an exception of another type (std::bad_alloc, std::out_of_range: input that was
// not checked before use), an empty message, or a broken invariant (the target throws
// Finding).
#pragma once

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rockfrac::fuzz {

// A broken invariant that is not a crash (e.g. an accepted scenario that does not survive
// its own dump and reload).
struct Finding : std::logic_error {
  using std::logic_error::logic_error;
};

struct Target {
  std::string name;
  std::string description;
  // Inputs generated at start-up (a checkpoint of a real run, PNGs written by rockfrac)
  // that join the corpus files: they follow the current file formats without committed
  // binaries going stale.
  std::function<std::vector<std::string>()> generated_seeds;
  // Generated inputs that must be rejected (a NaN coordinate in a checkpoint, a PNG cut
  // before IEND): replayed as regressions, and seeds of the fuzzer too.
  std::function<std::vector<std::string>()> generated_rejects;
  std::function<void(const std::string& input)> run;
};

// Every target; `work_dir` is a private scratch folder the targets may write into (their
// inputs go there as files for the readers that take a path).
std::vector<Target> make_targets(const std::filesystem::path& work_dir);

}  // namespace rockfrac::fuzz

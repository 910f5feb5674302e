// Helpers of the app tests: a scratch folder of scenario files and the repository root.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/cli.h"

namespace rockfrac::app::test {

// The repository root: $ROCKFRAC_SOURCE_DIR (set by ctest) or the configure-time path.
inline std::filesystem::path source_dir() {
  if (const char* env = std::getenv("ROCKFRAC_SOURCE_DIR")) return env;
  return ROCKFRAC_TEST_SOURCE_DIR;
}

// A fresh folder for one test, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("rockfrac_app_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  // Writes `text` (bytes as given) to name, relative to the folder; returns the full path.
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const std::filesystem::path file = path_ / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

struct CliResult {
  int code = -1;
  std::string out;
  std::string err;
};

// Runs `rockfrac <args...>` in-process; `wire` makes the hooks, printing to the same streams
// as the command line (app/cli/commands.h standard_hooks, or test doubles).
inline CliResult run_rockfrac(
    const std::vector<std::string>& args,
    const std::function<CommandHooks(std::ostream&, std::ostream&)>& wire) {
  std::vector<std::string> storage = {"rockfrac"};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);
  std::ostringstream out, err;
  const CommandHooks hooks = wire(out, err);
  CliResult r;
  r.code = run_cli(static_cast<int>(storage.size()), argv.data(), hooks, out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

inline CliResult run_rockfrac(const std::vector<std::string>& args,
                              const CommandHooks& hooks = {}) {
  return run_rockfrac(args, [&](std::ostream&, std::ostream&) { return hooks; });
}

}  // namespace rockfrac::app::test

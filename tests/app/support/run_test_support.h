// Helpers of the game-loop tests: resolved scenario files a test can edit, the real
// executable as a child process, and readers of the run folder's files.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "app/config/scenario.h"
#include "app/run/run_loop.h"
#include "tests/app/support/test_support.h"

namespace rockfrac::app::test {

// A fast scenario (scenarios/fast/<name>.toml) with --set overrides, written as one
// self-contained TOML file (dump_config: every key on its own line, no includes).
inline std::filesystem::path write_resolved_scenario(const ScratchDir& dir, const std::string& file,
                                                     const std::string& fast_scenario,
                                                     const std::vector<std::string>& sets) {
  std::vector<Override> overrides;
  for (const std::string& s : sets) overrides.push_back(parse_override(s));
  const LoadedScenario s =
      load_scenario(source_dir() / "scenarios" / "fast" / (fast_scenario + ".toml"), overrides);
  return dir.write(file, dump_config(s.config));
}

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Comma-separated cells of every line (no quoting: curves.csv has none).
inline std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_text(file));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

struct ExeResult {
  int code = -1;
  std::string out, err;
};

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs `rockfrac <args>` through the shell (after `prefix`, e.g. "ulimit -f 8;"), with its
// output captured in files of `dir`.
inline ExeResult run_executable(const std::vector<std::string>& args,
                                const std::filesystem::path& dir, const std::string& prefix = "") {
  std::string command = prefix + " " + shell_quote(ROCKFRAC_EXECUTABLE);
  for (const std::string& a : args) command.append(" ").append(shell_quote(a));
  const auto out = dir / "exe_stdout.txt", err = dir / "exe_stderr.txt";
  command.append(" > ").append(shell_quote(out.string()));
  command.append(" 2> ").append(shell_quote(err.string()));
  const int status = std::system(std::string("bash -c ").append(shell_quote(command)).c_str());
  ExeResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

struct LoopOptions {
  bool resume = false;  // --resume out_dir
  bool render = false;
  // Once this many frames are written, take_interrupts reports `signals` interrupts at its
  // 10th call from then on, i.e. in the middle of the next frame's steps, as a SIGINT
  // would arrive; 0 = never.
  std::int64_t interrupt_after = 0;
  int signals = 1;
  // When set, replaces the scripted interrupts above: what take_interrupts returns.
  std::function<int()> interrupts = {};
  std::string ffmpeg = "ffmpeg";  // the animation encoder (LoopIo::ffmpeg)
};

// `rockfrac run SCENARIO --out out_dir` (or --resume) through the game loop in-process.
inline CliResult run_loop_in_process(const std::filesystem::path& scenario,
                                     const std::filesystem::path& out_dir,
                                     const LoopOptions& options = {}) {
  RunRequest request;
  request.scenario_file = scenario;
  request.scenario = load_scenario(scenario);
  request.out_dir = out_dir;
  request.render = options.render;
  if (options.resume) request.resume_dir = out_dir;
  std::ostringstream out, err;
  int countdown = -1;
  LoopIo io;
  io.out = &out;
  io.err = &err;
  io.on_frame = [&](const RunLoop& loop) {
    if (options.interrupt_after > 0 && loop.frames_written() == options.interrupt_after)
      countdown = 10;
  };
  io.take_interrupts = [&] { return countdown > 0 && --countdown == 0 ? options.signals : 0; };
  if (options.interrupts) io.take_interrupts = options.interrupts;
  io.ffmpeg = options.ffmpeg;
  RunLoop loop(request, io);
  CliResult r;
  r.code = loop.run();
  r.out = out.str();
  r.err = err.str();
  return r;
}

// Every file below dir whose name marks it as a temporary of an atomic write.
inline std::vector<std::string> temporary_files(const std::filesystem::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos)
      found.push_back(e.path().string());
  return found;
}

}  // namespace rockfrac::app::test

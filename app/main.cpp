// rockfrac: the command-line entry point. Everything but the wiring lives in
// rockfrac_app_lib (app/cli.h, app/commands.h) so that tests run the same code in-process.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "app/cli.h"
#include "app/commands.h"
#include "render/diff_command.h"

namespace {

// OpenMP threads that wait by spinning take the cores llvmpipe renders with, and on a
// shared machine they made the solver 20x slower (docs/performance.md "Game loop").
// libgomp reads OMP_WAIT_POLICY once, when it is loaded, so the variable is set and the
// program started again when the caller did not choose a policy.
void exec_with_passive_openmp_wait(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  setenv("OMP_WAIT_POLICY", "passive", 1);
  execv("/proc/self/exe", argv);  // returns only on failure: then go on as we are
}

}  // namespace

int main(int argc, char** argv) {
  exec_with_passive_openmp_wait(argv);
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  rockfrac::app::CommandHooks hooks = rockfrac::app::standard_hooks(
      std::cout, std::cerr, ec ? std::filesystem::path(argv[0]) : self);
  hooks.diff = [](int argc, char** argv) { return rockfrac::render::diff_command(argc, argv); };
  return rockfrac::app::run_cli(argc, argv, hooks, std::cout, std::cerr);
}

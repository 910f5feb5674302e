// rockfrac: the command-line entry point. Everything but the wiring lives in
// rockfrac_app_lib (app/cli/cli.h, app/cli/commands.h) so that tests run the same code in-process.
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string_view>

#include "app/cli/cli.h"
#include "app/cli/commands.h"
#include "app/cli/diff_command.h"
#include "app/cli/requests.h"

namespace {

// How OpenMP threads wait between the ~11 parallel loops of a step (docs/performance.md
// "OpenMP waits"). libgomp's default spins ~300,000 times before sleeping: on a shared machine
// that made the solver 20x slower (docs/performance.md "Game loop"). Sleeping at once
// (OMP_WAIT_POLICY=passive, the choice until 2026-12-24) costs a wake-up of ~60 us per loop on
// this VM, a third of a 2-thread step. A short spin (GOMP_SPINCOUNT=1000) before sleeping
// keeps both: 1.37x the passive step on an idle 2-core machine, about 0.8x passive only
// when two 2-thread runs share 2 cores. libgomp reads the variables once, when it is
// loaded, so they are set and the program started again when the caller chose neither.
constexpr const char* kOpenMpSpinCount = "1000";

void exec_with_short_openmp_spin(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr) return;
  setenv("GOMP_SPINCOUNT", kOpenMpSpinCount, 1);
  execv("/proc/self/exe", argv);  // returns only on failure: then go on as we are
}

// `run`, `sweep` and `calibrate` poll SIGINT and SIGTERM (app/sys/process.h InterruptSignals). They
// are blocked from the first instruction, before the re-exec above (the mask survives execv) and
// the reading of the scenario, so that a Ctrl-C in the first milliseconds is handled like any later
// one (exit 130 after the first frame) instead of killing the process by the default action. Every
// other command keeps the default: Ctrl-C ends it at once.
void block_interrupts_for_polling_commands(int argc, char** argv) {
  const std::string_view command = argc > 1 ? argv[1] : "";
  sigset_t interrupts;
  sigemptyset(&interrupts);
  sigaddset(&interrupts, SIGINT);
  sigaddset(&interrupts, SIGTERM);
  const bool polls = command == "run" || command == "sweep" || command == "calibrate";
  pthread_sigmask(polls ? SIG_BLOCK : SIG_UNBLOCK, &interrupts, nullptr);
}

// The polling commands keep SIGINT and SIGTERM blocked until the process ends, so a signal
// after their last poll (app/cli/commands.cpp run_command's, once its threads are gone) would
// stay pending and be dropped at exit, and the command would end 0. It ends as interrupted
// instead, like one that came just before that poll; its files are complete.
int end_interrupted_if_signalled(std::string_view command, int code) {
  sigset_t pending;
  if (code != 0 || sigpending(&pending) != 0) return code;
  if (!sigismember(&pending, SIGINT) && !sigismember(&pending, SIGTERM)) return code;
  rockfrac::app::report_interrupt_after_end(std::cerr, command);
  return rockfrac::app::exit_interrupted;
}

}  // namespace

int main(int argc, char** argv) {
  block_interrupts_for_polling_commands(argc, argv);
  exec_with_short_openmp_spin(argv);
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  rockfrac::app::CommandHooks hooks = rockfrac::app::standard_hooks(
      std::cout, std::cerr, ec ? std::filesystem::path(argv[0]) : self);
  hooks.diff = [](int argc, char** argv) { return rockfrac::app::diff_command(argc, argv); };
  const int code = rockfrac::app::run_cli(argc, argv, hooks, std::cout, std::cerr);
  return end_interrupted_if_signalled(argc > 1 ? argv[1] : "", code);
}

// Child processes (ffmpeg, the runs of a sweep) and the interrupt signals of long commands.
//
// Interrupts without a signal handler or global flag: a long command blocks SIGINT and
// SIGTERM in its main thread before any other thread exists (every thread it starts
// inherits the mask), and polls for them with sigtimedwait(). Child processes start with
// an empty mask and default dispositions, in their own process group when the parent
// handles the interrupt for them: a sweep forwards SIGINT to its runs, a run kills its
// ffmpeg (run_process with `stop`), so a half-encoded animation never gets its final name.
#pragma once

#include <signal.h>
#include <sys/types.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace rockfrac::app {

class InterruptSignals {
 public:
  // Blocks SIGINT and SIGTERM in the calling thread. Call before any thread is started.
  InterruptSignals();
  // Restores the previous mask (a pending SIGINT is then delivered as usual).
  ~InterruptSignals();
  InterruptSignals(const InterruptSignals&) = delete;
  InterruptSignals& operator=(const InterruptSignals&) = delete;

  // How many of SIGINT/SIGTERM arrived since the last call (0, 1 or 2: each is counted
  // once while pending). Never blocks.
  int take();
  // Waits up to `seconds` for one of them; true if one arrived (and was taken).
  bool wait(double seconds);

 private:
  sigset_t blocked_{};
  sigset_t previous_{};
};

// Starts argv[0] (searched in PATH) with stdout and stderr appended to `log` ("" keeps
// them), stdin from /dev/null, an empty signal mask, and in its own process group when
// `own_group` (so a terminal's Ctrl-C reaches only the parent, which forwards it).
// Returns the pid, or -1 with `error` set (e.g. the program is not installed).
pid_t start_process(const std::vector<std::string>& argv, const std::filesystem::path& log,
                    bool own_group, std::string& error);

// start_process for a run of a sweep: in its own process group, and sent SIGTERM by the kernel
// when the process that started it dies (prctl PR_SET_PDEATHSIG), so that a sweep killed
// with SIGKILL (or an MPI rank killed with its job) leaves no run going on alone; the run
// checkpoints on SIGTERM and the next sweep resumes it. argv[0] is a path (not searched in
// PATH). Started with fork() and only async-signal-safe calls before execv(), so it may be
// called from a process with other threads (an MPI rank). The descriptors the caller holds
// open without FD_CLOEXEC (a FolderLock) are inherited.
pid_t start_supervised_process(const std::vector<std::string>& argv,
                               const std::filesystem::path& log, std::string& error);

// A child whose standard input is a pipe this process writes into (an encoder fed frames).
struct PipedProcess {
  pid_t pid = -1;
  int input = -1;  // the pipe's write end (O_CLOEXEC: no other child inherits it)
};

// Starts argv[0] (searched in PATH before the fork) in its own process group, with stdin the
// read end of a new pipe, stdout and stderr appended to `log`, an empty signal mask, at nice
// value `nice` (setpriority, before it starts any thread, so its threads have it too), and
// killed (SIGKILL) by the kernel when this process dies (PR_SET_PDEATHSIG): a run that crashes
// or is killed leaves no encoder finishing a file on its own. fork() and only
// async-signal-safe calls before execv(), so it may be called while other threads run.
// Returns pid -1 with `error` set when it cannot start.
PipedProcess start_piped_process(const std::vector<std::string>& argv,
                                 const std::filesystem::path& log, int nice, std::string& error);

// An exclusive flock() of DIR/.lock, inherited by the children started while it is held, so
// that the lock lives as long as the run that holds it: a sweep started again while a run of
// an earlier one is still checkpointing waits for it rather than writing the same folder.
class FolderLock {
 public:
  // Takes the lock, waiting for its holder when another process has it (`waited` says so).
  // Throws std::runtime_error naming the file when it cannot be opened.
  explicit FolderLock(const std::filesystem::path& dir, bool* waited = nullptr);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  // Closes this process's descriptor; the lock stays with the children that inherited it.
  void hand_over();

 private:
  int fd_ = -1;
};

// Waits for pid; returns its exit code, 128 + signal when it was killed by one.
int wait_process(pid_t pid);

// What run_process returns when `stop` ended the child.
inline constexpr int process_stopped = -2;

// start_process (in its own process group when `stop` is given, so that a terminal's
// Ctrl-C reaches only rockfrac) + wait_process; -1 when it could not start (error set).
// While the child runs, `stop` (if any) is asked every 20 ms; once it says true the child
// and its process group are killed (SIGKILL: what it was writing is discarded anyway), it
// is reaped, and the result is process_stopped.
int run_process(const std::vector<std::string>& argv, const std::filesystem::path& log,
                std::string& error, const std::function<bool()>& stop = nullptr);

// Several run_process side by side: at most `parallel` (>= 1) children at a time, started in
// list order, each in its own process group when `stop` is given. Returns one result per
// command, as run_process's: the exit code, -1 with errors[i] set when it could not start,
// process_stopped when `stop` said true while it ran (it and every other running child are
// killed and reaped) or before it started (it never starts). `stop` is asked every 20 ms.
// Waits for the children `pids` (started in their own process groups), asking `stop` (if
// any) every 20 ms; once it says true, every one still running is killed with its process
// group and reaped. Returns one result per pid, as run_process's (process_stopped for those
// killed).
std::vector<int> wait_processes(const std::vector<pid_t>& pids,
                                const std::function<bool()>& stop = nullptr);

std::vector<int> run_processes(const std::vector<std::vector<std::string>>& commands,
                               const std::filesystem::path& log, std::size_t parallel,
                               std::vector<std::string>& errors,
                               const std::function<bool()>& stop = nullptr);

}  // namespace rockfrac::app

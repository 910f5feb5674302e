#include "app/sys/process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace rockfrac::app {

InterruptSignals::InterruptSignals() {
  sigemptyset(&blocked_);
  sigaddset(&blocked_, SIGINT);
  sigaddset(&blocked_, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &blocked_, &previous_);
}

InterruptSignals::~InterruptSignals() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }

int InterruptSignals::take() {
  int count = 0;
  const timespec zero{0, 0};
  while (count < 2 && sigtimedwait(&blocked_, nullptr, &zero) > 0) ++count;
  return count;
}

bool InterruptSignals::wait(double seconds) {
  timespec timeout;
  timeout.tv_sec = static_cast<time_t>(seconds);
  timeout.tv_nsec = static_cast<long>((seconds - std::floor(seconds)) * 1e9);
  return sigtimedwait(&blocked_, nullptr, &timeout) > 0;
}

pid_t start_process(const std::vector<std::string>& argv, const std::filesystem::path& log,
                    bool own_group, std::string& error) {
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  if (!log.empty()) {
    posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(),
                                     O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  }
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  short flags = POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF;
  if (own_group) {
    posix_spawnattr_setpgroup(&attributes, 0);
    flags |= POSIX_SPAWN_SETPGROUP;
  }
  posix_spawnattr_setflags(&attributes, flags);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int status = posix_spawnp(&pid, args[0], &files, &attributes, args.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&files);
  if (status != 0) {
    error = "cannot start " + argv[0] + ": " + std::strerror(status);
    return -1;
  }
  return pid;
}

namespace {

int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

// wait_process, asking `stop` every 20 ms (short against an encoder's seconds, long
// against the cost of a waitpid).
int wait_process_unless(pid_t pid, const std::function<bool()>& stop) {
  for (;;) {
    int status = 0;
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) return exit_code_of(status);
    if (done < 0 && errno != EINTR) return -1;
    if (stop()) {
      kill(-pid, SIGKILL);  // its process group (run_process starts one): helpers die too
      wait_process(pid);
      return process_stopped;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// In a child after fork(): stdout and stderr appended to `log_path` (kept when empty), the
// default dispositions of SIGINT, SIGTERM and SIGPIPE, an empty signal mask. Async-signal-safe
// calls only; false when the log cannot be opened.
bool prepare_forked_child(const std::string& log_path) {
  if (!log_path.empty()) {
    const int out = open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (out < 0) return false;
    dup2(out, STDOUT_FILENO);
    dup2(out, STDERR_FILENO);
  }
  struct sigaction defaults {};
  defaults.sa_handler = SIG_DFL;
  for (int s : {SIGINT, SIGTERM, SIGPIPE}) sigaction(s, &defaults, nullptr);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  return true;
}

}  // namespace

pid_t start_supervised_process(const std::vector<std::string>& argv,
                               const std::filesystem::path& log, std::string& error) {
  std::vector<char*> args;  // built before fork(): the child may not allocate
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const std::string log_path = log.string();
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    error = "cannot start " + argv[0] + ": " + std::strerror(errno);
    return -1;
  }
  if (pid > 0) return pid;
  // The child: async-signal-safe calls only, then execv; exit code 127 when it fails.
  if (prctl(PR_SET_PDEATHSIG, SIGTERM) != 0 || getppid() != parent) _exit(127);
  setpgid(0, 0);
  const int in = open("/dev/null", O_RDONLY);
  if (in >= 0) dup2(in, STDIN_FILENO);
  if (!prepare_forked_child(log_path)) _exit(127);
  execv(args[0], args.data());
  _exit(127);
}

namespace {

// argv[0] if it names a path, else the first executable of that name in PATH ("" if none).
std::string find_program(const std::string& name) {
  if (name.empty()) return "";
  if (name.find('/') != std::string::npos) return name;
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t at = 0;
  while (at <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', at), dirs.size());
    const std::string dir = end > at ? dirs.substr(at, end - at) : ".";
    const std::string candidate = dir + "/" + name;
    struct stat st {};
    if (stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
        access(candidate.c_str(), X_OK) == 0)
      return candidate;
    at = end + 1;
  }
  return "";
}

}  // namespace

PipedProcess start_piped_process(const std::vector<std::string>& argv,
                                 const std::filesystem::path& log, int nice, std::string& error) {
  const std::string program = find_program(argv.at(0));
  if (program.empty()) {
    error = "cannot start " + argv[0] + ": not found in PATH";
    return {};
  }
  std::vector<char*> args;  // built before fork(): the child may not allocate
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args[0] = const_cast<char*>(program.c_str());
  args.push_back(nullptr);
  const std::string log_path = log.string();
  int ends[2];
  if (pipe2(ends, O_CLOEXEC) != 0) {
    error = "cannot start " + argv[0] + ": pipe: " + std::strerror(errno);
    return {};
  }
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    error = "cannot start " + argv[0] + ": " + std::strerror(errno);
    close(ends[0]);
    close(ends[1]);
    return {};
  }
  if (pid == 0) {  // the child: async-signal-safe calls only, then execv; 127 when it fails
    if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || getppid() != parent) _exit(127);
    setpgid(0, 0);
    setpriority(PRIO_PROCESS, 0, nice);
    if (dup2(ends[0], STDIN_FILENO) < 0) _exit(127);  // dup2 clears O_CLOEXEC on stdin
    if (!prepare_forked_child(log_path)) _exit(127);
    execv(args[0], args.data());
    _exit(127);
  }
  close(ends[0]);  // else the writer would never see EPIPE once the child is gone
  return {pid, ends[1]};
}

FolderLock::FolderLock(const std::filesystem::path& dir, bool* waited) {
  const std::filesystem::path file = dir / ".lock";
  fd_ = open(file.c_str(), O_RDWR | O_CREAT, 0644);  // no O_CLOEXEC: children inherit it
  if (fd_ < 0) throw std::runtime_error("cannot open " + file.string() + ": " + std::strerror(errno));
  const bool free = flock(fd_, LOCK_EX | LOCK_NB) == 0;
  if (waited) *waited = !free;
  if (!free)
    while (flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
    }
}

FolderLock::~FolderLock() { hand_over(); }

void FolderLock::hand_over() {
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
}

int wait_process(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return exit_code_of(status);
}

int run_process(const std::vector<std::string>& argv, const std::filesystem::path& log,
                std::string& error, const std::function<bool()>& stop) {
  const pid_t pid = start_process(argv, log, static_cast<bool>(stop), error);
  if (pid < 0) return -1;
  return stop ? wait_process_unless(pid, stop) : wait_process(pid);
}

namespace {

struct Running {
  std::size_t index;  // into the command list
  pid_t pid;
};

// Reaps the children of `running` that have ended (their result into codes); keeps the rest.
void reap_finished(std::vector<Running>& running, std::vector<int>& codes) {
  std::erase_if(running, [&](const Running& r) {
    int status = 0;
    const pid_t done = waitpid(r.pid, &status, WNOHANG);
    if (done == 0 || (done < 0 && errno == EINTR)) return false;  // still running
    codes[r.index] = done == r.pid ? exit_code_of(status) : -1;
    return true;
  });
}

}  // namespace

std::vector<int> wait_processes(const std::vector<pid_t>& pids,
                                const std::function<bool()>& stop) {
  std::vector<int> codes(pids.size(), process_stopped);
  std::vector<Running> running;
  for (std::size_t i = 0; i < pids.size(); ++i) running.push_back({i, pids[i]});
  for (;;) {
    reap_finished(running, codes);
    if (running.empty()) return codes;
    if (stop && stop()) {
      for (const Running& r : running) kill(-r.pid, SIGKILL);  // process groups: helpers too
      for (const Running& r : running) wait_process(r.pid);    // their codes stay stopped
      return codes;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

std::vector<int> run_processes(const std::vector<std::vector<std::string>>& commands,
                               const std::filesystem::path& log, std::size_t parallel,
                               std::vector<std::string>& errors,
                               const std::function<bool()>& stop) {
  std::vector<int> codes(commands.size(), process_stopped);
  errors.assign(commands.size(), "");
  std::vector<Running> running;
  std::size_t next = 0;
  for (;;) {
    reap_finished(running, codes);
    if (stop && stop()) {
      for (const Running& r : running) kill(-r.pid, SIGKILL);  // process groups: helpers too
      for (const Running& r : running) wait_process(r.pid);    // their codes stay stopped
      return codes;
    }
    for (; next < commands.size() && running.size() < std::max<std::size_t>(parallel, 1); ++next) {
      const pid_t pid = start_process(commands[next], log, static_cast<bool>(stop), errors[next]);
      if (pid < 0)
        codes[next] = -1;
      else
        running.push_back({next, pid});
    }
    if (running.empty() && next == commands.size()) return codes;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace rockfrac::app

// rockfrac_fuzz: an in-process mutation fuzzer over every reader of user and machine input
// (tests/fuzz/README.md, docs/reliability.md).
//
//   rockfrac_fuzz --list
//   rockfrac_fuzz TARGET [--corpus DIR]... [--dict FILE] [--cases N] [--seconds S]
//                 [--seed K] [--timeout S] [--rss-limit-mb M] [--max-len BYTES]
//                 [--artifacts DIR]
//   rockfrac_fuzz TARGET --replay FILE_OR_DIR...
//
// Built with the sanitizers (cmake -DROCKFRAC_SANITIZE=ON), a crash or sanitizer report
// ends the process; the input of the case is written to the artifacts folder first (the
// sanitizer death callback or a fatal-signal handler). A watchdog thread ends a case that
// runs past --timeout (a hang) or a process whose resident memory passes --rss-limit-mb.
// An exception other than std::runtime_error, an empty message or a broken invariant is
// a finding as well (tests/fuzz/targets.h). Exit 0: no finding; 1: findings; 2: usage.
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "tests/fuzz/mutator.h"
#include "tests/fuzz/targets.h"

// Sanitizer options of this executable: an allocation past 2 GiB is a report (an input
// that sizes a buffer before checking it), not an allocation that may never be touched.
extern "C" const char* __asan_default_options() {
  return "max_allocation_size_mb=2048:allocator_may_return_null=0:detect_leaks=0";
}
extern "C" void __sanitizer_set_death_callback(void (*callback)()) __attribute__((weak));

namespace rockfrac::fuzz {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Options {
  std::string target;
  std::vector<fs::path> corpus;
  std::vector<fs::path> dictionaries;
  std::vector<fs::path> replay;
  bool replaying = false;
  std::uint64_t cases = 0;  // 0: no limit (then --seconds must be given)
  double seconds = 0.0;
  std::uint64_t seed = 1;
  double timeout = 20.0;  // [s] a case running longer is a hang
  std::uint64_t rss_limit_mb = 2048;
  std::size_t max_length = 1 << 20;  // [bytes]
  fs::path artifacts = "fuzz-artifacts";
};

// What the crash handlers and the watchdog need, set before each case. Plain globals: the
// signal handler may only read them.
struct CurrentCase {
  const std::string* input = nullptr;
  std::atomic<std::int64_t> started_ns{0};  // 0 between cases
  char artifact_prefix[4096] = {};
};
CurrentCase current;

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
}

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

// Async-signal-safe: writes the current input to <artifacts>/<kind>-current and says so.
void dump_current(const char* kind) {
  if (current.input == nullptr) return;
  char path[4200];
  std::snprintf(path, sizeof path, "%s%s-input", current.artifact_prefix, kind);
  const int fd = ::open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return;
  const char* data = current.input->data();
  std::size_t left = current.input->size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n <= 0) break;
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  ::close(fd);
  const char note[] = "rockfrac_fuzz: the input of this case is in ";
  (void)!::write(2, note, sizeof note - 1);
  (void)!::write(2, path, std::strlen(path));
  (void)!::write(2, "\n", 1);
}

void on_sanitizer_death() { dump_current("crash"); }

void on_fatal_signal(int signal) {
  dump_current("crash");
  ::raise(signal);  // SA_RESETHAND restored the default action
}

// The handlers run on a stack of their own: a stack overflow (deep recursion in a parser)
// leaves no room on the thread's stack.
void install_crash_handlers() {
  if (__sanitizer_set_death_callback != nullptr) __sanitizer_set_death_callback(on_sanitizer_death);
  static std::vector<char> handler_stack(1 << 16);
  stack_t alternate{};
  alternate.ss_sp = handler_stack.data();
  alternate.ss_size = handler_stack.size();
  ::sigaltstack(&alternate, nullptr);
  struct sigaction action {};
  action.sa_handler = on_fatal_signal;
  action.sa_flags = SA_ONSTACK | SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  for (int s : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) ::sigaction(s, &action, nullptr);
}

std::uint64_t resident_mb() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t size = 0, resident = 0;
  statm >> size >> resident;
  return resident * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE)) >> 20;
}

std::uint64_t peak_resident_mb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stoull(line.substr(6)) >> 10;
  return 0;
}

// Ends the process when a case hangs or the memory passes the limit (exit 3 and 4).
void watchdog(const Options& options, const std::atomic<bool>& done) {
  while (!done.load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const std::int64_t started = current.started_ns.load();
    if (started != 0 && (now_ns() - started) * 1e-9 > options.timeout) {
      std::cerr << "rockfrac_fuzz: HANG: a case ran longer than " << options.timeout << " s\n";
      dump_current("hang");
      std::_Exit(3);
    }
    if (resident_mb() > options.rss_limit_mb) {
      std::cerr << "rockfrac_fuzz: OUT OF MEMORY: resident memory " << resident_mb()
                << " MiB > --rss-limit-mb " << options.rss_limit_mb << "\n";
      dump_current("oom");
      std::_Exit(4);
    }
  }
}

std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot read");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<fs::path> files_in(const fs::path& path) {
  if (!fs::is_directory(path)) return {path};
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(path))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

struct Outcome {
  bool accepted = false;
  std::optional<std::string> finding;  // empty: accepted, or rejected cleanly
};

// One case.
Outcome run_case(const Target& target, const std::string& input) {
  current.input = &input;
  current.started_ns.store(now_ns());
  Outcome outcome;
  std::optional<std::string>& finding = outcome.finding;
  try {
    target.run(input);
    outcome.accepted = true;
  } catch (const Finding& e) {
    finding = std::string("broken invariant: ") + e.what();
  } catch (const std::runtime_error& e) {
    if (std::strlen(e.what()) == 0) finding = "rejected with an empty message";
  } catch (const std::exception& e) {
    finding = std::string("unexpected exception (not a clean rejection): ") + e.what();
  } catch (...) {
    finding = "an exception of a non-standard type";
  }
  current.started_ns.store(0);
  current.input = nullptr;
  return outcome;
}

void save_finding(const Options& options, const std::string& input, const std::string& what) {
  char name[64];
  std::snprintf(name, sizeof name, "finding-%016llx", static_cast<unsigned long long>(fnv1a(input)));
  const fs::path file = options.artifacts / name;
  std::ofstream(file, std::ios::binary).write(input.data(), static_cast<std::streamsize>(input.size()));
  std::cerr << "rockfrac_fuzz: FINDING (" << what << "): input in " << file.string() << "\n";
}

// The target's generated seeds, then every file named.
int replay(const Target& target, const Options& options) {
  int findings = 0, cases = 0;
  const auto replay_generated = [&](const std::vector<std::string>& inputs, bool must_reject) {
    for (const std::string& input : inputs) {
      ++cases;
      Outcome outcome = run_case(target, input);
      if (!outcome.finding && outcome.accepted && must_reject)
        outcome.finding = "accepted, but this generated input must be rejected";
      if (outcome.finding) {
        std::cerr << "rockfrac_fuzz: generated input " << cases << ": " << *outcome.finding << "\n";
        ++findings;
      }
    }
  };
  replay_generated(target.generated_seeds(), false);
  replay_generated(target.generated_rejects(), true);
  for (const fs::path& root : options.replay) {
    for (const fs::path& file : files_in(root)) {
      ++cases;
      std::cerr << "rockfrac_fuzz: replaying " << file.string() << "\n";
      Outcome outcome = run_case(target, read_bytes(file));
      // A regression named reject-* is an input that must be refused (issue 13 found some
      // that were silently accepted: `key = {}`, a PNG without IEND).
      if (!outcome.finding && outcome.accepted && file.filename().string().rfind("reject-", 0) == 0)
        outcome.finding = "accepted, but the input must be rejected (its name starts with reject-)";
      if (outcome.finding) {
        std::cerr << "rockfrac_fuzz: " << file.string() << ": " << *outcome.finding << "\n";
        ++findings;
      }
    }
  }
  std::cout << "rockfrac_fuzz " << target.name << ": replayed " << cases << " inputs, "
            << findings << " findings, peak resident memory " << peak_resident_mb() << " MiB\n";
  return findings == 0 && cases > 0 ? 0 : 1;
}

std::vector<std::string> load_corpus(const Target& target, const Options& options) {
  std::vector<std::string> corpus = target.generated_seeds();
  for (std::string& reject : target.generated_rejects()) corpus.push_back(std::move(reject));
  for (const fs::path& root : options.corpus)
    for (const fs::path& file : files_in(root)) corpus.push_back(read_bytes(file));
  return corpus;
}

int fuzz(const Target& target, const Options& options) {
  std::vector<std::string> corpus = load_corpus(target, options);
  std::vector<std::string> dictionary;
  for (const fs::path& d : options.dictionaries) {
    auto tokens = read_dictionary(d.string());
    dictionary.insert(dictionary.end(), tokens.begin(), tokens.end());
  }
  // The seeds themselves first: each must be accepted or cleanly rejected.
  std::uint64_t cases = 0, findings = 0;
  for (const std::string& seed : corpus) {
    ++cases;
    if (auto finding = run_case(target, seed).finding) save_finding(options, seed, *finding), ++findings;
  }
  Mutator mutator(options.seed, corpus, dictionary, options.max_length);
  const auto start = Clock::now();
  auto last_report = start;
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  while ((options.cases == 0 || cases < options.cases) &&
         (options.seconds <= 0.0 || elapsed() < options.seconds)) {
    const std::string input = mutator.next();
    ++cases;
    if (auto finding = run_case(target, input).finding) save_finding(options, input, *finding), ++findings;
    if (Clock::now() - last_report > std::chrono::seconds(10)) {
      last_report = Clock::now();
      std::cerr << "rockfrac_fuzz " << target.name << ": " << cases << " cases, " << findings
                << " findings, " << static_cast<long>(cases / std::max(elapsed(), 1e-9))
                << " cases/s, resident " << resident_mb() << " MiB\n";
    }
  }
  std::cout << "rockfrac_fuzz " << target.name << ": " << cases << " cases (" << corpus.size()
            << " seeds, seed " << options.seed << ") in " << static_cast<long>(elapsed())
            << " s, " << findings << " findings, 0 crashes, 0 hangs, peak resident memory "
            << peak_resident_mb() << " MiB\n";
  return findings == 0 ? 0 : 1;
}

[[noreturn]] void usage(const std::string& problem) {
  std::cerr << "rockfrac_fuzz: " << problem
            << "\nusage: rockfrac_fuzz --list\n"
               "       rockfrac_fuzz TARGET [--corpus DIR]... [--dict FILE]... [--cases N]\n"
               "                     [--seconds S] [--seed K] [--timeout S (20)]\n"
               "                     [--rss-limit-mb M (2048)] [--max-len BYTES (1048576)]\n"
               "                     [--artifacts DIR (fuzz-artifacts)]\n"
               "       rockfrac_fuzz TARGET --replay FILE_OR_DIR...\n";
  std::exit(2);
}

double number_argument(const std::string& flag, const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(v >= 0)) usage(flag + " takes a number >= 0, not '" + text + "'");
  return v;
}

Options parse_options(int argc, char** argv) {
  Options o;
  if (argc < 2) usage("name a target (--list lists them)");
  o.target = argv[1];
  for (int i = 2; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--replay") {
      o.replaying = true;
      for (++i; i < argc; ++i) o.replay.emplace_back(argv[i]);
      break;
    }
    if (i + 1 >= argc) usage(flag + " needs a value");
    const char* value = argv[++i];
    if (flag == "--corpus") o.corpus.emplace_back(value);
    else if (flag == "--dict") o.dictionaries.emplace_back(value);
    else if (flag == "--cases") o.cases = static_cast<std::uint64_t>(number_argument(flag, value));
    else if (flag == "--seconds") o.seconds = number_argument(flag, value);
    else if (flag == "--seed") o.seed = static_cast<std::uint64_t>(number_argument(flag, value));
    else if (flag == "--timeout") o.timeout = number_argument(flag, value);
    else if (flag == "--rss-limit-mb") o.rss_limit_mb = static_cast<std::uint64_t>(number_argument(flag, value));
    else if (flag == "--max-len") o.max_length = static_cast<std::size_t>(number_argument(flag, value));
    else if (flag == "--artifacts") o.artifacts = value;
    else usage("unknown option " + flag);
  }
  if (!o.replaying && o.cases == 0 && o.seconds <= 0.0) usage("give --cases or --seconds");
  return o;
}

// A private scratch folder under the system's temporary folder, removed at exit.
struct WorkDir {
  fs::path path;
  WorkDir() {
    std::string pattern = (fs::temp_directory_path() / "rockfrac-fuzz-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("cannot make a temporary folder");
    path = pattern;
  }
  ~WorkDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

int main_fuzz(int argc, char** argv) {
  if (argc == 2 && std::string(argv[1]) == "--list") {
    WorkDir work;
    for (const Target& t : make_targets(work.path)) std::cout << t.name << "\t" << t.description << "\n";
    return 0;
  }
  const Options options = parse_options(argc, argv);
  WorkDir work;
  const std::vector<Target> targets = make_targets(work.path);
  const auto target = std::find_if(targets.begin(), targets.end(),
                                   [&](const Target& t) { return t.name == options.target; });
  if (target == targets.end()) {
    std::cerr << "rockfrac_fuzz: no target '" << options.target << "' (--list lists them)\n";
    return 2;
  }
  fs::create_directories(options.artifacts);
  const std::string prefix = (fs::absolute(options.artifacts) / "").string();
  std::snprintf(current.artifact_prefix, sizeof current.artifact_prefix, "%s", prefix.c_str());
  install_crash_handlers();
  std::atomic<bool> done{false};
  std::thread dog(watchdog, std::cref(options), std::cref(done));
  const int code = options.replaying ? replay(*target, options) : fuzz(*target, options);
  done.store(true);
  dog.join();
  return code;
}

}  // namespace
}  // namespace rockfrac::fuzz

int main(int argc, char** argv) { return rockfrac::fuzz::main_fuzz(argc, argv); }

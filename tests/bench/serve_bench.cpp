// What --serve costs a run (issue 16 acceptance 1 and 3; docs/performance.md "Live view"):
// the same scenario run by the rockfrac executable without --serve, with --serve and no
// client, and with --serve and 50 clients polling like the page does (live.json, the new
// curve rows and the newest frame every 500 ms). The three kinds are interleaved, round by
// round in rotating order, so that drifting load on a shared machine hits them alike.
//
//   rockfrac_bench_serve [--rounds N] [--clients N] [SCENARIO] [--set KEY=VALUE ...]
//
// Prints each run's wall time (the child's start to its exit), the CPU time of the rockfrac
// process (user + system, its server threads included; steadier than the wall time on a
// loaded machine) and that of the polling clients, and per kind the medians and their ratio
// to the unserved run's.
#include <httplib.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Options {
  int rounds = 3;
  int clients = 50;
  std::string scenario = std::string(ROCKFRAC_SOURCE_DIR) + "/scenarios/fast/brazilian_fast.toml";
  std::vector<std::string> sets;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--rounds" && i + 1 < argc)
      o.rounds = std::stoi(argv[++i]);
    else if (a == "--clients" && i + 1 < argc)
      o.clients = std::stoi(argv[++i]);
    else if (a == "--set" && i + 1 < argc)
      o.sets.push_back(argv[++i]);
    else
      o.scenario = a;
  }
  return o;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

pid_t spawn(std::vector<std::string> argv, const fs::path& log) {
  std::vector<char*> raw;
  for (std::string& a : argv) raw.push_back(a.data());
  raw.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  pid_t pid = -1;
  if (posix_spawn(&pid, raw[0], &actions, nullptr, raw.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// One page's polling: live.json, the curve rows it lacks, the newest frame when it changed.
void poll_like_the_page(const std::string& host, int port, const std::atomic<bool>& stop,
                        std::atomic<long>& requests) {
  httplib::Client client(host, port);
  client.set_read_timeout(10, 0);
  long rows = 0, frame = -1;
  while (!stop) {
    if (const auto live = client.Get("/live.json"); live && live->status == 200) {
      ++requests;
      const auto j = nlohmann::json::parse(live->body, nullptr, false);
      if (!j.is_discarded()) {
        if (j["curve"]["rows"].get<long>() > rows &&
            client.Get(("/curves.json?from=" + std::to_string(rows)).c_str()))
          rows = j["curve"]["rows"].get<long>(), ++requests;
        const auto& f = j["frames"][0]["frame"];
        if (f.is_number() && f.get<long>() != frame &&
            client.Get(("/frame/" + j["frames"][0]["field"].get<std::string>() + ".png").c_str()))
          frame = f.get<long>(), ++requests;
      }
    }
    for (int k = 0; k < 5 && !stop; ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

double cpu_seconds(const rusage& u) {
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double own_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return cpu_seconds(u);
}

struct Result {
  double wall = 0.0;        // [s]
  double cpu = 0.0;         // the rockfrac process [s]
  double client_cpu = 0.0;  // this process's polling threads [s]
  long requests = 0;
  std::string state_hash;
};

Result run_once(const Options& o, const fs::path& dir, bool serve, int clients) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<std::string> argv = {ROCKFRAC_EXECUTABLE, "run", o.scenario, "--out", dir.string()};
  for (const std::string& s : o.sets) argv.insert(argv.end(), {"--set", s});
  if (serve) argv.insert(argv.end(), {"--serve", "127.0.0.1:0"});
  const auto t0 = Clock::now();
  const double own0 = own_cpu_seconds();
  const pid_t pid = spawn(argv, dir.string() + ".log");
  std::atomic<bool> stop = false;
  std::atomic<long> requests = 0;
  std::vector<std::thread> pollers;
  if (clients > 0) {
    std::string url;
    while (url.empty() && waitpid(pid, nullptr, WNOHANG) == 0) {
      const auto j = nlohmann::json::parse(read_text(dir / "live.json"), nullptr, false);
      if (!j.is_discarded() && j["url"].is_string()) url = j["url"];
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    const auto colon = url.rfind(':');
    const int port = url.empty() ? 0 : std::stoi(url.substr(colon + 1));
    for (int c = 0; c < clients && port > 0; ++c)
      pollers.emplace_back(poll_like_the_page, "127.0.0.1", port, std::cref(stop),
                           std::ref(requests));
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  Result r;
  r.wall = std::chrono::duration<double>(Clock::now() - t0).count();
  r.cpu = cpu_seconds(usage);
  stop = true;
  for (std::thread& t : pollers) t.join();
  r.client_cpu = own_cpu_seconds() - own0;
  r.requests = requests;
  const auto summary = nlohmann::json::parse(read_text(dir / "summary.json"), nullptr, false);
  if (!summary.is_discarded()) r.state_hash = summary.value("state_hash", "");
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty()      ? 0.0
         : v.size() % 2 ? v[v.size() / 2]
                        : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

}  // namespace

int main(int argc, char** argv) {
  signal(SIGPIPE, SIG_IGN);
  const Options o = parse(argc, argv);
  const fs::path base =
      fs::temp_directory_path() / ("rockfrac_bench_serve_" + std::to_string(getpid()));
  struct Kind {
    const char* name;
    bool serve;
    int clients;
    std::vector<double> walls, cpus, client_cpus;
  };
  std::vector<Kind> kinds = {{"unserved", false, 0, {}, {}, {}},
                             {"served", true, 0, {}, {}, {}},
                             {"served+clients", true, o.clients, {}, {}, {}}};
  std::string hash;
  bool same_hash = true;
  std::printf("%-16s %5s %10s %10s %12s %10s\n", "kind", "round", "wall [s]", "cpu [s]",
              "client cpu", "requests");
  for (int round = 0; round < o.rounds; ++round)
    for (std::size_t k = 0; k < kinds.size(); ++k) {
      Kind& kind = kinds[(k + round) % kinds.size()];  // rotate the order every round
      const Result r = run_once(o, base / kind.name, kind.serve, kind.clients);
      kind.walls.push_back(r.wall);
      kind.cpus.push_back(r.cpu);
      kind.client_cpus.push_back(r.client_cpu);
      if (hash.empty()) hash = r.state_hash;
      same_hash = same_hash && r.state_hash == hash && !hash.empty();
      std::printf("%-16s %5d %10.3f %10.3f %12.3f %10ld\n", kind.name, round + 1, r.wall, r.cpu,
                  r.client_cpu, r.requests);
      std::fflush(stdout);
    }
  const double wall0 = median(kinds[0].walls), cpu0 = median(kinds[0].cpus);
  std::printf("\n%-16s %12s %10s %12s %10s %14s\n", "kind", "median wall", "/ unserved",
              "median cpu", "/ unserved", "client cpu [s]");
  for (const Kind& k : kinds)
    std::printf("%-16s %12.3f %10.4f %12.3f %10.4f %14.3f\n", k.name, median(k.walls),
                median(k.walls) / wall0, median(k.cpus), median(k.cpus) / cpu0,
                median(k.client_cpus));
  std::printf("state hash %s in every run: %s\n", same_hash ? "the same" : "DIFFERS", hash.c_str());
  fs::remove_all(base);
  return same_hash ? 0 : 1;
}

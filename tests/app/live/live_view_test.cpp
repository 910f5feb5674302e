// The live view (issue 16, app/live/live_view.h, app/live/live_server.h): live.json and live.png in
// the run folder, the --serve routes through an HTTP client, the same state hash and frames
// with and without --serve, and the page in a real browser (headless Chromium).
#include <arpa/inet.h>
#include <httplib.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <nlohmann/json.hpp>
#include <regex>
#include <thread>

#include "app/cli/cli.h"
#include "app/live/live_server.h"
#include "tests/app/support/run_test_support.h"

extern char** environ;

namespace rockfrac::app::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace std::chrono_literals;

// `rockfrac ARGS...` in the background, its output in files of `dir`.
class Child {
 public:
  Child(const std::vector<std::string>& args, const fs::path& dir) {
    std::vector<std::string> argv = {ROCKFRAC_EXECUTABLE};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> raw;
    for (std::string& a : argv) raw.push_back(a.data());
    raw.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, (dir / "child_stdout.txt").c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, (dir / "child_stderr.txt").c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (posix_spawn(&pid_, raw[0], &actions, nullptr, raw.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~Child() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  // SIGINT (Ctrl-C), then the exit code.
  int interrupt_and_wait() {
    kill(pid_, SIGINT);
    return wait();
  }
  int wait() {
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  bool running() const { return pid_ > 0 && waitpid(pid_, nullptr, WNOHANG) == 0; }

 private:
  pid_t pid_ = -1;
};

std::optional<json> read_json(const fs::path& file) {
  const std::string text = read_text(file);
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  return j;
}

// Waits (up to `limit`) until the run's live.json satisfies `done`.
std::optional<json> wait_for_live(const fs::path& run_dir,
                                  const std::function<bool(const json&)>& done,
                                  std::chrono::seconds limit = 120s) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < until) {
    if (const auto j = read_json(run_dir / "live.json"); j && done(*j)) return j;
    std::this_thread::sleep_for(100ms);
  }
  return std::nullopt;
}

// A small disc that runs until it is interrupted: frames every 5e-5 of strain (about 100
// steps), one 128 x 128 field.
fs::path endless_scenario(const ScratchDir& dir) {
  return write_resolved_scenario(dir, "endless.toml", "brazilian_fast",
                                 {"stop.nominal_strain=0.05", "output.frame_strain_interval=5e-5",
                                  "output.fields=[\"damage\"]", "output.image_width=128",
                                  "output.image_height=128", "output.animation=false"});
}

// The endless run with --serve 127.0.0.1:0 --watch; port stays 0 when it did not come up.
struct ServedRun {
  ScratchDir dir;
  fs::path scenario = endless_scenario(dir);
  fs::path out = dir.path() / "run";
  Child child{
      {"run", scenario.string(), "--out", out.string(), "--watch", "--serve", "127.0.0.1:0"},
      dir.path()};
  std::string host;
  int port = 0;

  ServedRun() {
    const auto live = wait_for_live(out, [](const json& j) { return j["url"].is_string(); });
    if (!live) return;
    const std::string url = (*live)["url"];
    static const std::regex address(R"(http://([0-9.]+):([0-9]+)/)");
    std::smatch m;
    if (!std::regex_match(url, m, address)) return;
    host = m[1];
    port = std::stoi(m[2]);
  }
  std::string url() const { return "http://" + host + ":" + std::to_string(port) + "/"; }
};

// `count` connections that send the start of a request line and nothing more.
std::vector<int> stall_connections(int port, int count) {
  std::vector<int> fds;
  for (int i = 0; i < count; ++i) {
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0) {
      const char partial[] = "GET /live.json HT";
      EXPECT_EQ(send(fd, partial, sizeof partial - 1, 0), static_cast<ssize_t>(sizeof partial - 1));
    }
    fds.push_back(fd);
  }
  return fds;
}

TEST(ServeAddress, ParsesHostAndPort) {
  const auto port_only = parse_serve_address("8080");
  ASSERT_TRUE(port_only);
  EXPECT_EQ(port_only->host, "127.0.0.1");  // loopback unless a host is named
  EXPECT_EQ(port_only->port, 8080);
  const auto any = parse_serve_address("0.0.0.0:0");
  ASSERT_TRUE(any);
  EXPECT_EQ(any->host, "0.0.0.0");
  EXPECT_EQ(any->port, 0);
  for (const char* bad : {"", "http", "65536", "-1", ":80", "localhost:", "80x"})
    EXPECT_FALSE(parse_serve_address(bad)) << bad;
}

TEST(ServeCli, RejectsAMalformedAddressWithTheOptionNamed) {
  const CliResult r = run_rockfrac(
      {"run", (source_dir() / "scenarios/fast/brazilian_fast.toml").string(), "--serve", "port80"});
  EXPECT_EQ(r.code, exit_usage);
  EXPECT_NE(r.err.find("--serve port80: expected [HOST:]PORT"), std::string::npos) << r.err;
}

// A second server on a port in use is refused with the address named.
TEST(LiveServer, PortInUseIsRefusedWithTheAddressNamed) {
  const auto channel = std::make_shared<LiveChannel>();
  const auto first = LiveServer::for_run({"127.0.0.1", 0}, channel);
  ASSERT_GT(first->port(), 0);
  const std::string address = "127.0.0.1:" + std::to_string(first->port());
  try {
    LiveServer::for_run({"127.0.0.1", first->port()}, channel);
    ADD_FAILURE() << "a second server listened on " << address;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("--serve " + address + ": cannot listen"),
              std::string::npos)
        << e.what();
  }
  httplib::Client client("127.0.0.1", first->port());
  const auto before_first_frame = client.Get("/live.json");
  ASSERT_TRUE(before_first_frame);
  EXPECT_EQ(before_first_frame->status, 503);
}

// live.json holds the run panel and live.png the newest damage frame, without --serve.
TEST(LiveFiles, RunFolderHoldsThePanelAndTheNewestFrame) {
  const ScratchDir dir;
  const fs::path scenario = write_resolved_scenario(
      dir, "s.toml", "brazilian_fast",
      {"stop.nominal_strain=4e-4", "output.fields=[\"damage\"]", "output.animation=false"});
  const ExeResult r = run_executable(
      {"run", scenario.string(), "--out", (dir.path() / "run").string()}, dir.path());
  ASSERT_EQ(r.code, exit_ok) << r.err;
  const auto live = read_json(dir.path() / "run" / "live.json");
  ASSERT_TRUE(live);
  const auto summary = read_json(dir.path() / "run" / "summary.json");
  EXPECT_EQ((*live)["status"], "complete");
  EXPECT_EQ((*live)["scenario"], "brazilian_fast");
  EXPECT_EQ((*live)["step"], (*summary)["steps"]);
  EXPECT_TRUE((*live)["url"].is_null());
  const std::int64_t last = (*summary)["frames"].get<std::int64_t>() - 1;
  EXPECT_EQ((*live)["frame"], last);
  EXPECT_EQ((*live)["frames"][0]["frame"], last);  // finish() sees every frame on disk
  EXPECT_EQ(read_text(dir.path() / "run" / "live.png"),
            read_text(frame_path(dir.path() / "run", "damage", last)));
  bool has_rate_param = false;
  for (const json& p : (*live)["parameters"])
    if (p["key"] == "loading.strain_rate") has_rate_param = p["reload"] == "live";
  EXPECT_TRUE(has_rate_param);
  EXPECT_TRUE(temporary_files(dir.path() / "run").empty());
}

// Every route with its content type; unknown routes, traversal attempts and oversized
// requests get 4xx, and the run goes on.
TEST(LiveServer, RoutesAnswerWithTheirTypesAndRefuseTheRest) {
  const auto run = std::make_unique<ServedRun>();
  ASSERT_GT(run->port, 0) << read_text(run->dir.path() / "child_stderr.txt");
  httplib::Client client(run->host, run->port);
  client.set_read_timeout(10, 0);
  const auto frame_on_disk = wait_for_live(run->out, [](const json& j) {
    return j["frames"][0]["frame"].is_number() && j["curve"]["rows"].get<int>() > 1;
  });
  ASSERT_TRUE(frame_on_disk);
  const std::int64_t step_before = (*frame_on_disk)["step"];

  struct Expect {
    std::string path, type;
  };
  for (const Expect& e : std::vector<Expect>{{"/", "text/html; charset=utf-8"},
                                             {"/live.json", "application/json"},
                                             {"/curves.json", "application/json"},
                                             {"/curves.json?from=1", "application/json"},
                                             {"/frame/damage.png", "image/png"},
                                             {"/frame/damage.png?n=0", "image/png"},
                                             {"/live.png", "image/png"}}) {
    const auto res = client.Get(e.path.c_str());
    ASSERT_TRUE(res) << e.path;
    EXPECT_EQ(res->status, 200) << e.path;
    EXPECT_EQ(res->get_header_value("Content-Type"), e.type) << e.path;
    if (e.type == "image/png") {
      EXPECT_EQ(res->body.substr(1, 3), "PNG") << e.path;
    }
    if (e.type == "application/json") {
      EXPECT_FALSE(json::parse(res->body, nullptr, false).is_discarded()) << e.path;
    }
  }
  const auto page = client.Get("/");
  EXPECT_EQ(page->body.find("http"), page->body.find("http://"))
      << "the page fetches nothing from elsewhere";
  EXPECT_EQ(page->body.find("src=\"http"), std::string::npos);

  for (const char* path :
       {"/nothing", "/frame/sxx.png", "/frame/damage.png?n=99999", "/frame/damage.png?n=-1",
        "/frame/../summary.json", "/frame/..%2fsummary.json", "/%2e%2e/%2e%2e/etc/passwd",
        "/../../etc/passwd", "/frame/damage.png/../../checkpoint.bin", "/curves.json?from=x",
        "/live.json/..", "/run/0/live.png"}) {
    const auto res = client.Get(path);
    ASSERT_TRUE(res) << path;
    EXPECT_GE(res->status, 400) << path;
    EXPECT_LT(res->status, 500) << path;
  }
  const auto posted = client.Post("/live.json", "x", "text/plain");
  ASSERT_TRUE(posted);
  EXPECT_EQ(posted->status, 405);
  const auto oversized = client.Post("/live.json", std::string(64 * 1024, 'x'), "text/plain");
  ASSERT_TRUE(oversized);
  EXPECT_EQ(oversized->status, 413);
  const auto long_uri = client.Get(("/" + std::string(10000, 'a')).c_str());
  ASSERT_TRUE(long_uri);
  EXPECT_EQ(long_uri->status, 414);

  // Clients that send half a request and vanish hold every server thread (for up to the 5 s
  // read timeout); the run goes on meanwhile, two frames at least, and the server recovers.
  std::vector<int> stalled = stall_connections(run->port, 16);
  const std::int64_t frame_stalled = (*read_json(run->out / "live.json"))["frame"];
  const auto later = wait_for_live(
      run->out,
      [&](const json& j) {
        return j["step"].get<std::int64_t>() > step_before &&
               j["frame"].get<std::int64_t>() >= frame_stalled + 2;
      },
      60s);
  EXPECT_TRUE(later) << "the run stopped advancing";
  for (const int fd : stalled) close(fd);
  const auto after_stall = client.Get("/live.json");
  ASSERT_TRUE(after_stall);
  EXPECT_EQ(after_stall->status, 200);
  EXPECT_TRUE(run->child.running());
  EXPECT_EQ(run->child.interrupt_and_wait(), exit_interrupted);
  EXPECT_EQ((*read_json(run->out / "summary.json"))["status"], "interrupted");
}

void replace_in_file(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = read_text(file);
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const fs::path temporary = file.string() + ".edit";
  std::ofstream(temporary, std::ios::binary) << text;
  fs::rename(temporary, file);
}

// A restart edit begins a new curve: /curves.json moves to the next generation and starts
// again from the new run's first rows; the page resets on the generation (app/live/live_page.cpp).
TEST(LiveServer, RestartEditBeginsANewCurveGeneration) {
  const auto run = std::make_unique<ServedRun>();
  ASSERT_GT(run->port, 0) << read_text(run->dir.path() / "child_stderr.txt");
  httplib::Client client(run->host, run->port);
  ASSERT_TRUE(wait_for_live(run->out, [](const json& j) { return j["curve"]["rows"] > 30; }));
  const json before = json::parse(client.Get("/curves.json")->body);
  EXPECT_EQ(before["generation"], 0);
  replace_in_file(run->scenario, "material = \"elastic\"", "material = \"utss_damage\"");
  const auto restarted = wait_for_live(run->out, [](const json& j) {
    return j["reload"].is_object() && j["reload"]["outcome"] == "restarted";
  });
  ASSERT_TRUE(restarted);
  EXPECT_EQ((*restarted)["curve"]["generation"], 1);
  const json after = json::parse(client.Get("/curves.json")->body);
  EXPECT_EQ(after["generation"], 1);
  // The new generation is the new run's curve from its initial state, not the old run's
  // continued: its first point is at zero strain. (How far the new run has got when the
  // test first sees it depends on the machine's load, so no frame count is asserted.)
  ASSERT_FALSE(after["points"].empty());
  EXPECT_EQ(after["from"], 0);
  EXPECT_EQ(after["points"][0][0].get<double>(), 0.0);
  EXPECT_EQ(run->child.interrupt_and_wait(), exit_interrupted);
}

std::string state_hash_of(const fs::path& run) {
  return (*read_json(run / "summary.json"))["state_hash"];
}

// Serving (with a client polling every route meanwhile) changes neither the state nor a frame.
TEST(LiveServer, StateHashAndFramesAreTheSameWithAndWithoutServe) {
  const ScratchDir dir;
  const fs::path scenario = write_resolved_scenario(
      dir, "s.toml", "brazilian_fast", {"stop.nominal_strain=4e-4", "output.animation=false"});
  const fs::path plain = dir.path() / "plain", served = dir.path() / "served";
  ASSERT_EQ(run_executable({"run", scenario.string(), "--out", plain.string()}, dir.path()).code,
            exit_ok);
  Child child({"run", scenario.string(), "--out", served.string(), "--serve", "127.0.0.1:0"},
              dir.path());
  const auto live = wait_for_live(served, [](const json& j) { return j["url"].is_string(); });
  ASSERT_TRUE(live);
  const std::string url = (*live)["url"];
  std::atomic<int> answers = 0;
  std::thread poller([&] {
    httplib::Client client(url.substr(0, url.size() - 1));
    while (child.running())
      for (const char* path : {"/live.json", "/curves.json", "/frame/damage.png", "/frame/syy.png"})
        if (const auto res = client.Get(path); res && res->status == 200) ++answers;
  });
  EXPECT_EQ(child.wait(), exit_ok);
  poller.join();
  EXPECT_GT(answers.load(), 4);
  EXPECT_EQ(state_hash_of(plain), state_hash_of(served));
  int frames = 0;
  for (const auto& e : fs::directory_iterator(plain / "frames")) {
    EXPECT_EQ(read_text(e.path()), read_text(served / "frames" / e.path().filename()))
        << e.path().filename();
    ++frames;
  }
  EXPECT_GT(frames, 4);
}

// `rockfrac sweep --serve`: a row per run with its status and rate, each run's newest frame.
TEST(LiveServer, SweepPageListsTheRunsWithTheirNewestFrames) {
  const ScratchDir dir;
  write_resolved_scenario(dir, "base.toml", "brazilian_fast",
                          {"stop.nominal_strain=2e-3", "output.frame_strain_interval=5e-5",
                           "output.fields=[\"damage\"]", "output.animation=false"});
  const fs::path sweep = dir.write(
      "rates.toml",
      "schema_version = 1\n[sweep]\nbase = \"base.toml\"\nrun_name = "
      "\"disc_{loading.strain_rate}\"\n[vary]\nloading.strain_rate = [\"10 /s\", \"20 /s\"]\n");
  Child child(
      {"sweep", sweep.string(), "--out", (dir.path() / "sweep").string(), "--serve", "127.0.0.1:0"},
      dir.path());
  std::smatch m;
  static const std::regex address(R"(live view on http://127\.0\.0\.1:([0-9]+)/)");
  std::string err;
  for (int i = 0; i < 600 && !std::regex_search(err, m, address); ++i) {
    std::this_thread::sleep_for(100ms);
    err = read_text(dir.path() / "child_stderr.txt");
  }
  ASSERT_TRUE(m.size() == 2) << err;
  httplib::Client client("127.0.0.1", std::stoi(m[1]));
  json table;
  for (int i = 0; i < 600; ++i) {
    const auto res = client.Get("/sweep.json");
    ASSERT_TRUE(res);
    EXPECT_EQ(res->get_header_value("Content-Type"), "application/json");
    table = json::parse(res->body);
    if (table["runs"][0]["frame"].is_number()) break;
    std::this_thread::sleep_for(100ms);
  }
  ASSERT_EQ(table["runs"].size(), 2u);
  EXPECT_EQ(table["runs"][0]["name"], "disc_10");
  EXPECT_EQ(table["runs"][1]["strain_rate_per_s"], 20.0);
  EXPECT_EQ(table["runs"][1]["varied"], "loading.strain_rate = 20 /s");
  EXPECT_NE(table["runs"][0]["status"], "waiting") << table.dump();
  const auto frame = client.Get("/run/0/live.png");
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->status, 200);
  EXPECT_EQ(frame->get_header_value("Content-Type"), "image/png");
  const auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_NE(page->body.find("id=\"runs\""), std::string::npos);
  for (const char* path : {"/run/2/live.png", "/run/0/../../base.toml", "/run/x/live.json",
                           "/live.json", "/frame/damage.png"}) {
    const auto res = client.Get(path);
    ASSERT_TRUE(res) << path;
    EXPECT_EQ(res->status, 404) << path;
  }
  EXPECT_EQ(child.interrupt_and_wait(), exit_interrupted);
}

// ---------------------------------------------------------------- the page in a browser

std::optional<std::string> find_browser() {
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    const std::string found = "/usr/bin/" + std::string(name);
    if (fs::exists(found)) return found;
  }
  return std::nullopt;
}

// The page's DOM after `budget_ms` of (virtual) time in headless Chromium.
std::string dump_dom(const std::string& browser, const std::string& url, const ScratchDir& dir,
                     int budget_ms = 3000) {
  const ExeResult r = [&] {
    std::string command = "timeout 90 " + shell_quote(browser) +
                          " --headless --no-sandbox --disable-gpu --no-first-run "
                          "--user-data-dir=" +
                          shell_quote((dir.path() / "chromium-profile").string()) +
                          " --virtual-time-budget=" + std::to_string(budget_ms) + " --dump-dom " +
                          shell_quote(url) + " > " +
                          shell_quote((dir.path() / "dom.html").string()) + " 2> " +
                          shell_quote((dir.path() / "chromium.log").string());
    ExeResult result;
    result.code = std::system(("bash -c " + shell_quote(command)).c_str());
    result.out = read_text(dir.path() / "dom.html");
    return result;
  }();
  return r.out;
}

// The text of the element with id `id` (no nested tags), or "".
std::string element_text(const std::string& dom, const std::string& id) {
  const std::regex element("id=\"" + id + "\"[^>]*>([^<]*)<");
  std::smatch m;
  return std::regex_search(dom, m, element) ? m[1].str() : "";
}

std::string reload_box(const std::string& dom) {
  const auto start = dom.find("id=\"reload\"");
  if (start == std::string::npos) return "";
  return dom.substr(start, dom.find("</div></div>", start) - start);
}

int line_of(const fs::path& file, const std::string& text) {
  std::istringstream in(read_text(file));
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (line.find(text) != std::string::npos) return n;
  }
  return 0;
}

// A served endless run and the browser that opens its page; skipped without a browser.
class LivePageInBrowser : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto found = find_browser();
    if (!found)
      GTEST_SKIP() << "no chromium binary in /usr/bin (scripts/install-deps.sh installs "
                      "Debian's chromium); the browser test cannot run here";
    browser = *found;
    run = std::make_unique<ServedRun>();
    ASSERT_GT(run->port, 0) << read_text(run->dir.path() / "child_stderr.txt");
    url = run->url();
  }
  std::string dom() const { return dump_dom(browser, url, run->dir); }

  std::string browser, url;
  std::unique_ptr<ServedRun> run;
};

TEST_F(LivePageInBrowser, ShowsTheStepAdvancingAndAHotReloadWithinTwoFrames) {
  const std::string first = dom();
  const std::string step_text = element_text(first, "step");
  ASSERT_FALSE(step_text.empty()) << first.substr(0, 2000);
  const std::int64_t first_step = std::stoll(step_text);
  EXPECT_EQ(element_text(first, "scenario").rfind("brazilian_fast", 0), 0u);
  EXPECT_NE(first.find("id=\"img-damage\""), std::string::npos);

  const json before_edit = *read_json(run->out / "live.json");
  const std::int64_t edit_frame = before_edit["frame"];
  replace_in_file(run->scenario, "strain_rate = \"10 /s\"", "strain_rate = \"12 /s\"");
  const auto applied = wait_for_live(run->out, [&](const json& j) {
    return j["reload"].is_object() || j["frame"].get<std::int64_t>() > edit_frame + 3;
  });
  ASSERT_TRUE(applied);
  const std::string second = dom();
  EXPECT_GT(std::stoll(element_text(second, "step")), first_step) << "the step did not advance";
  const std::string box = reload_box(second);
  EXPECT_NE(box.find("data-outcome=\"applied\""), std::string::npos) << box;
  EXPECT_NE(box.find("loading.strain_rate: 10 /s -&gt; 12 /s (live)"), std::string::npos) << box;
  const std::regex frame_attribute("data-frame=\"([0-9]+)\"");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(box, m, frame_attribute)) << box;
  // The loop polls the scenario before every frame: the edit shows in the frame after the one
  // on disk when it was saved, or the next (the save may fall in the middle of a poll).
  EXPECT_LE(std::stoll(m[1]) - edit_frame, 2) << box;
  EXPECT_EQ(element_text(second, "rate"), "12 /s");
  EXPECT_EQ(run->child.interrupt_and_wait(), exit_interrupted);
}

TEST_F(LivePageInBrowser, ShowsAMalformedEditWithFileLineAndKey) {
  ASSERT_TRUE(wait_for_live(run->out, [](const json& j) { return j["frame"].get<int>() >= 1; }));
  const int line = line_of(run->scenario, "strain_rate = \"10 /s\"");
  replace_in_file(run->scenario, "strain_rate = \"10 /s\"", "strain_rate = \"-5 /s\"");
  ASSERT_TRUE(wait_for_live(run->out, [](const json& j) { return j["reload"].is_object(); }));
  const std::string page = dom();
  const std::string box = reload_box(page);
  EXPECT_NE(box.find("data-outcome=\"invalid\""), std::string::npos) << box;
  EXPECT_NE(
      box.find(run->scenario.string() + ":" + std::to_string(line) + ": key loading.strain_rate: "),
      std::string::npos)
      << box;
  EXPECT_EQ(element_text(page, "rate"), "10 /s") << "the run goes on with the previous settings";
  EXPECT_EQ(run->child.interrupt_and_wait(), exit_interrupted);
}

}  // namespace
}  // namespace rockfrac::app::test

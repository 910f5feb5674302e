// The live web server (app/live/live_server.h) on cpp-httplib.
#include "app/live/live_server.h"

#include <httplib.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <charconv>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "app/run/run_summary.h"

namespace rockfrac::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Worker threads of the server: few, and below the solver's priority (Linux nice is per
// thread). 8 keep a page, a script polling and several browsers answered while idle
// keep-alive connections hold some of them.
constexpr std::size_t server_threads = 8;
constexpr int server_nice = 10;

void lower_this_thread_priority() {
  static thread_local bool lowered = false;
  if (lowered) return;
  lowered = true;
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), server_nice);
}

// httplib's pool whose threads lower their priority before their first request.
class NicedPool final : public httplib::TaskQueue {
 public:
  NicedPool() : pool_(server_threads) {}
  void enqueue(std::function<void()> fn) override {
    pool_.enqueue([fn = std::move(fn)] {
      lower_this_thread_priority();
      fn();
    });
  }
  void shutdown() override { pool_.shutdown(); }

 private:
  httplib::ThreadPool pool_;
};

const char* const json_type = "application/json";
const char* const png_type = "image/png";
const char* const html_type = "text/html; charset=utf-8";

std::optional<std::string> read_binary(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in && !in.eof()) return std::nullopt;
  return bytes.str();
}

// A non-negative integer query parameter; nullopt when absent, -1 when malformed.
std::optional<std::int64_t> index_parameter(const httplib::Request& req, const char* name) {
  if (!req.has_param(name)) return std::nullopt;
  const std::string text = req.get_param_value(name);
  std::int64_t v = -1;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || v < 0) return -1;
  return v;
}

void answer_text(httplib::Response& res, int status, const std::string& text) {
  res.status = status;
  res.set_content(text + "\n", "text/plain; charset=utf-8");
}

void answer_png(httplib::Response& res, const fs::path& file) {
  const auto bytes = read_binary(file);
  if (!bytes) return answer_text(res, 404, "no such frame yet: " + file.filename().string());
  res.set_content(*bytes, png_type);
}

void configure(httplib::Server& server) {
  server.new_task_queue = [] { return new NicedPool(); };
  // SO_REUSEADDR only: cpp-httplib's default SO_REUSEPORT would let a second run bind the
  // same port and the kernel share the connections between the two.
  server.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  server.set_payload_max_length(serve_max_body_bytes);
  server.set_read_timeout(5, 0);   // a client that stops sending frees its thread after 5 s
  server.set_write_timeout(5, 0);  // one that stops reading, too
  server.set_keep_alive_timeout(1);
  server.set_keep_alive_max_count(20);
  server.set_post_routing_handler([](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_header("X-Content-Type-Options", "nosniff");
  });
  server.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;
    const std::string why = res.status == 404   ? "no such route"
                            : res.status == 413 ? "request body too large"
                            : res.status == 414 ? "request URI too long"
                                                : "bad request";
    answer_text(res, res.status,
                std::to_string(res.status) + ": " + why + " (" + req.method + " " +
                    req.path.substr(0, 200) +
                    "); the live view is read-only and answers GET on /, /live.json, "
                    "/curves.json, /frame/<field>.png and /live.png");
  });
  // Methods that would change something: there is nothing to change.
  const auto refuse = [](const httplib::Request&, httplib::Response& res) {
    answer_text(res, 405, "405: the live view is read-only; edit the scenario file instead");
  };
  server.Post(".*", refuse);
  server.Put(".*", refuse);
  server.Patch(".*", refuse);
  server.Delete(".*", refuse);
}

// ---------------------------------------------------------------- run routes

void add_run_routes(httplib::Server& server, std::shared_ptr<const LiveChannel> channel) {
  server.Get("/", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(run_page_html(), html_type);
  });
  server.Get("/live.json", [channel](const httplib::Request&, httplib::Response& res) {
    const auto panel = channel->panel();
    if (!panel) return answer_text(res, 503, "the run has not written its first frame yet");
    res.set_content(panel->json, json_type);
  });
  server.Get("/curves.json", [channel](const httplib::Request& req, httplib::Response& res) {
    const auto from = index_parameter(req, "from");
    if (from && *from < 0) return answer_text(res, 400, "from: expected a row index >= 0");
    const CurveSlice slice =
        channel->curve_from(static_cast<std::size_t>(from.value_or(0)), serve_max_curve_points);
    std::string text = "{\"generation\":" + std::to_string(slice.generation) +
                       ",\"from\":" + std::to_string(slice.from) +
                       ",\"total\":" + std::to_string(slice.total) + ",\"points\":[";
    for (std::size_t i = 0; i < slice.points.size(); ++i) {
      const CurvePoint& p = slice.points[i];
      text += (i ? ",[" : "[") + json(p.nominal_strain).dump() + "," + json(p.force_top).dump() +
              "," + json(p.force_bottom).dump() + "," + json(p.force_average).dump() + "]";
    }
    res.set_content(text + "]}", json_type);
  });
  const auto serve_frame = [channel](const std::string& field, const httplib::Request& req,
                                     httplib::Response& res) {
    const auto panel = channel->panel();
    if (!panel) return answer_text(res, 404, "no frame yet");
    const auto it = std::find_if(panel->frames.begin(), panel->frames.end(),
                                 [&](const LiveFrame& f) { return f.field == field; });
    if (it == panel->frames.end())
      return answer_text(res, 404, "the run renders no field '" + field + "'");
    const auto n = index_parameter(req, "n");
    if (n && (*n < 0 || *n > it->frame))
      return answer_text(res, 404, "n: frames 0 to " + std::to_string(it->frame) + " are on disk");
    if (it->frame < 0) return answer_text(res, 404, "no frame of " + field + " on disk yet");
    answer_png(res, frame_path(panel->run_dir, field, n.value_or(it->frame)));
  };
  server.Get(R"(/frame/([a-z_]{1,32})\.png)",
             [serve_frame](const httplib::Request& req, httplib::Response& res) {
               serve_frame(req.matches[1], req, res);
             });
  server.Get("/live.png",
             [channel, serve_frame](const httplib::Request& req, httplib::Response& res) {
               const auto panel = channel->panel();
               if (!panel || panel->frames.empty()) return answer_text(res, 404, "no frame yet");
               serve_frame(panel->frames.front().field, req, res);
             });
}

// ---------------------------------------------------------------- sweep routes

// A run's row from its folder: live.json while it runs (and after, with its final status),
// summary.json for a run done before this sweep started, "waiting" otherwise.
json sweep_row(std::size_t index, const SweepEntry& e) {
  json row = {{"index", index},     {"name", e.name},      {"strain_rate_per_s", e.strain_rate},
              {"varied", e.varied}, {"status", "waiting"}, {"strength_Pa", nullptr},
              {"step", nullptr},    {"frame", nullptr},    {"nominal_strain", nullptr}};
  std::error_code ec;
  if (const auto live = read_binary(e.dir / "live.json")) {
    const json j = json::parse(*live, nullptr, false);
    if (!j.is_discarded()) {
      row["status"] = j.value("status", "running");
      if (j.contains("peak") && j["peak"].is_object()) row["strength_Pa"] = j["peak"]["stress_Pa"];
      row["step"] = j.value("step", json(nullptr));
      // the frame live.png shows (written before live.json names it)
      if (j.contains("frames") && !j["frames"].empty()) row["frame"] = j["frames"][0]["frame"];
      row["nominal_strain"] = j.value("nominal_strain", json(nullptr));
      return row;
    }
  }
  if (fs::exists(e.dir / "summary.json", ec)) try {
      const RunResult r = read_run_summary(e.dir / "summary.json");
      row["status"] = r.status;
      row["strength_Pa"] = r.strength;
    } catch (const std::exception&) {
    }
  return row;
}

void add_sweep_routes(httplib::Server& server, const std::string& title,
                      const std::vector<SweepEntry>& runs) {
  server.Get("/", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(sweep_page_html(), html_type);
  });
  server.Get("/sweep.json", [title, runs](const httplib::Request&, httplib::Response& res) {
    json rows = json::array();
    for (std::size_t i = 0; i < runs.size(); ++i) rows.push_back(sweep_row(i, runs[i]));
    res.set_content(json{{"sweep", title}, {"runs", rows}}.dump(), json_type);
  });
  const auto run_dir = [runs](const httplib::Request& req) -> std::optional<fs::path> {
    std::size_t i = 0;
    const std::string text = req.matches[1];
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), i);
    if (ec != std::errc() || i >= runs.size()) return std::nullopt;
    return runs[i].dir;
  };
  server.Get(R"(/run/(\d{1,6})/live\.png)",
             [run_dir](const httplib::Request& req, httplib::Response& res) {
               const auto dir = run_dir(req);
               if (!dir) return answer_text(res, 404, "no such run");
               answer_png(res, *dir / "live.png");
             });
  server.Get(R"(/run/(\d{1,6})/live\.json)",
             [run_dir](const httplib::Request& req, httplib::Response& res) {
               const auto dir = run_dir(req);
               const auto bytes = dir ? read_binary(*dir / "live.json") : std::nullopt;
               if (!bytes) return answer_text(res, 404, "no live.json for this run yet");
               res.set_content(*bytes, json_type);
             });
}

}  // namespace

struct LiveServer::Impl {
  httplib::Server server;
  std::string host;
  int port = 0;
  std::thread thread;

  void start(const ServeAddress& address) {
    host = address.host;
    port = address.port == 0 ? server.bind_to_any_port(host)
                             : (server.bind_to_port(host, address.port) ? address.port : -1);
    if (port <= 0)
      throw std::runtime_error("--serve " + host + ":" + std::to_string(address.port) +
                               ": cannot listen there (port in use, or no such local address)");
    thread = std::thread([this] {
      lower_this_thread_priority();
      server.listen_after_bind();
    });
  }
  ~Impl() {
    server.stop();
    if (thread.joinable()) thread.join();
  }
};

LiveServer::LiveServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
LiveServer::~LiveServer() = default;

std::unique_ptr<LiveServer> LiveServer::for_run(const ServeAddress& address,
                                                std::shared_ptr<const LiveChannel> channel) {
  auto impl = std::make_unique<Impl>();
  configure(impl->server);
  add_run_routes(impl->server, std::move(channel));
  impl->start(address);
  return std::unique_ptr<LiveServer>(new LiveServer(std::move(impl)));
}

std::unique_ptr<LiveServer> LiveServer::for_sweep(const ServeAddress& address, std::string title,
                                                  std::vector<SweepEntry> runs) {
  auto impl = std::make_unique<Impl>();
  configure(impl->server);
  add_sweep_routes(impl->server, title, runs);
  impl->start(address);
  return std::unique_ptr<LiveServer>(new LiveServer(std::move(impl)));
}

std::string LiveServer::url() const {
  const bool ipv6 = impl_->host.find(':') != std::string::npos;
  return "http://" + (ipv6 ? "[" + impl_->host + "]" : impl_->host) + ":" +
         std::to_string(impl_->port) + "/";
}

int LiveServer::port() const { return impl_->port; }

}  // namespace rockfrac::app

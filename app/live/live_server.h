// `--serve [HOST:]PORT`: the live web view of a run or a sweep (issue 16, docs/usage.md
// "Watching a run live"), a cpp-httplib server on threads of its own.
//
// Read-only by design: GET on fixed routes only, everything else 404 (an unknown method
// 400/405, a body or URI beyond the caps 413/414); the page, its script and its style are
// served from this file's strings, nothing is fetched from elsewhere; image routes read
// only frames/<field>_NNNNN.png of a field the run renders (or a sweep run's live.png).
//
// The server threads read what the loop publishes (app/live/live_view.h LiveChannel) and files
// the PNG writer has renamed into place; they run at a lower priority (nice + 10) so that
// 50 polling clients cost the solver little (docs/performance.md "Live view").
//
// Run routes:   /  /live.json  /curves.json?from=N  /frame/<field>.png[?n=N]  /live.png
// Sweep routes: /  /sweep.json  /run/<i>/live.json  /run/<i>/live.png
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/requests.h"
#include "app/live/live_view.h"

namespace rockfrac::app {

// A run of a sweep as the sweep page lists it.
struct SweepEntry {
  std::string name;
  std::filesystem::path dir;
  double strain_rate = 0.0;  // [1/s]
  std::string varied;        // "loading.strain_rate = 10 /s, ..."
};

// Requests beyond these get 413 (body) or 414 (URI, cpp-httplib's compiled-in 8192 bytes).
inline constexpr std::size_t serve_max_body_bytes = 1024;
// Curve points one /curves.json answer holds at most (the page asks again from there).
inline constexpr std::size_t serve_max_curve_points = 20000;

class LiveServer {
 public:
  // Binds (throws std::runtime_error naming the address when it cannot) and starts serving.
  static std::unique_ptr<LiveServer> for_run(const ServeAddress& address,
                                             std::shared_ptr<const LiveChannel> channel);
  static std::unique_ptr<LiveServer> for_sweep(const ServeAddress& address, std::string title,
                                               std::vector<SweepEntry> runs);
  ~LiveServer();  // stops listening and joins the threads
  LiveServer(const LiveServer&) = delete;
  LiveServer& operator=(const LiveServer&) = delete;

  std::string url() const;  // "http://127.0.0.1:8080/"
  int port() const;

  struct Impl;

 private:
  explicit LiveServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The pages, inline HTML with their script and style (app/live/live_page.cpp).
const std::string& run_page_html();
const std::string& sweep_page_html();

}  // namespace rockfrac::app

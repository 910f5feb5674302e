// FileWatcher: mtime and size polling of the scenario files (app/run/run_loop.h).
#include <system_error>

#include "app/run/run_loop.h"

namespace rockfrac::app {

namespace fs = std::filesystem;

FileWatcher::FileWatcher(fs::path scenario_file, std::vector<Override> overrides,
                         const std::vector<fs::path>& files)
    : scenario_file_(std::move(scenario_file)), overrides_(std::move(overrides)) {
  watch(files);
}

FileWatcher::Stamp FileWatcher::stamp(const fs::path& file) {
  Stamp s;
  s.file = file;
  std::error_code ec;
  s.time = fs::last_write_time(file, ec);
  if (ec) return s;
  s.size = fs::file_size(file, ec);
  s.exists = !ec;
  return s;
}

void FileWatcher::watch(const std::vector<fs::path>& files) {
  stamps_.clear();
  for (const fs::path& f : files) stamps_.push_back(stamp(f));
  if (files.empty()) stamps_.push_back(stamp(scenario_file_));
}

std::optional<ScenarioEdit> FileWatcher::poll() {
  bool changed = false;
  for (Stamp& s : stamps_) {
    const Stamp now = stamp(s.file);
    if (now == s) continue;
    s = now;
    changed = true;
  }
  if (!changed) return std::nullopt;
  ScenarioEdit edit;
  try {
    edit.scenario = load_scenario(scenario_file_, overrides_);
  } catch (const ConfigError& e) {
    for (const Diagnostic& d : e.diagnostics()) edit.error += d.format() + "\n";
    edit.diagnostics = e.diagnostics();
    if (!e.diagnostics().empty()) {
      const Diagnostic& d = e.diagnostics().front();
      edit.first_error = d.message + " (" +
                         source_location(fs::path(d.file).filename().string(), d.position) + ")";
    }
  }
  return edit;
}

}  // namespace rockfrac::app

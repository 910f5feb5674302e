// The include rules of docs/architecture.md, read from the sources themselves: every
// #include of every file under engine/, render/ and app/ is checked against who may include
// whom. A new include that points the wrong way fails here with the file, the line and the
// rule it breaks.
//
//   engine/  the solver: includes engine/ only (blind to render/ and app/)
//   render/  drawing:    includes render/ only (blind to engine/ and app/)
//   app/     in rooms (app/<room>/): each room includes itself and the rooms of the table
//            below, nothing else of app/; app/cli/requests.h is the only header of app/cli/
//            another room may include.
// Paths are in the repository-root form ("app/run/run_loop.h"); an include that names a
// project file relative to the including file ("live_view.h", "../render/x.h") is refused,
// because it would slip past these rules.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// What each room of app/ may include besides itself: repository-root path prefixes
// ("app/sys/" is a room, "app/cli/requests.h" one header). Keep in step with
// docs/architecture.md "Who may include whom" and the README.md of each room.
//   sys:    engine/, and render/file_target.h: the one rule for writing a file to a path the
//           user chose (render's PNG writer follows it too, so it lives below both).
//   config: a scenario or sweep file to a validated configuration; and render/format.h for
//           si_prefixes, the one SI prefix table (the unit parser reads what the labels write).
//   run:    one run: the loop, its outputs; it sees requests but not the parser.
//   live:   an observer of the run loop (LoopIo::on_frame), so above app/run/; the loop does
//           not know it is watched.
//   study:  sweeps of runs and the report over their folders.
//   cli:    the top: the parser and the commands, may include everything.
const std::map<std::string, std::vector<std::string>>& app_room_rules() {
  static const std::map<std::string, std::vector<std::string>> rules = {
      {"sys", {"engine/", "render/file_target.h"}},
      {"config", {"engine/", "app/sys/", "render/format.h"}},
      {"run", {"engine/", "render/", "app/sys/", "app/config/", "app/cli/requests.h"}},
      {"live", {"engine/", "render/", "app/sys/", "app/config/", "app/run/", "app/cli/requests.h"}},
      {"study",
       {"engine/", "render/", "app/sys/", "app/config/", "app/run/", "app/cli/requests.h"}},
      {"cli", {"engine/", "render/", "app/"}},
  };
  return rules;
}

bool starts_with(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

// The first folder of a repository-root path: "app/run/x.h" -> "app".
std::string top_folder(const std::string& path) { return path.substr(0, path.find('/')); }

// "app/run/run_loop.cpp" -> "run"; "" for a file directly in app/.
std::string app_room(const std::string& file) {
  const std::string rest = file.substr(4);  // after "app/"
  const auto slash = rest.find('/');
  return slash == std::string::npos ? "" : rest.substr(0, slash);
}

// Why `file` (repository-root path) may not include `target` (as written in its #include,
// already known to be a repository-root path of engine/, render/ or app/); nullopt when it
// may.
std::optional<std::string> broken_include_rule(const std::string& file, const std::string& target) {
  const std::string from = top_folder(file);
  const std::string to = top_folder(target);
  if (from == "engine" && to != "engine") return "engine/ is blind to render/ and app/";
  if (from == "render" && to != "render") return "render/ is blind to engine/ and app/";
  if (from != "app") return std::nullopt;
  const std::string room = app_room(file);
  if (room.empty()) return "every source of app/ lives in a room (app/<room>/)";
  const auto rules = app_room_rules().find(room);
  if (rules == app_room_rules().end())
    return "app/" + room + "/ is not a room of the table in tests/architecture/";
  if (starts_with(target, "app/" + room + "/")) return std::nullopt;
  for (const std::string& allowed : rules->second)
    if (starts_with(target, allowed)) return std::nullopt;
  return "app/" + room + "/ may not include " + target + " (docs/architecture.md)";
}

struct Include {
  std::string file;    // repository-root path of the including file
  int line = 0;        // 1-based
  std::string target;  // as written between the quotes or brackets
  bool quoted = false;
};

bool is_source(const fs::path& p) {
  const std::string ext = p.extension().string();
  return ext == ".h" || ext == ".hpp" || ext == ".cpp" || ext == ".cc" || ext == ".inl";
}

std::vector<Include> includes_under(const fs::path& root, const std::string& folder) {
  static const std::regex directive(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  std::vector<Include> found;
  for (const auto& entry : fs::recursive_directory_iterator(root / folder)) {
    if (!entry.is_regular_file() || !is_source(entry.path())) continue;
    const std::string file = fs::relative(entry.path(), root).generic_string();
    std::ifstream in(entry.path());
    int line_no = 0;
    for (std::string line; std::getline(in, line);) {
      ++line_no;
      std::smatch m;
      if (std::regex_search(line, m, directive))
        found.push_back({file, line_no, m[2].str(), m[1].str() == "\""});
    }
  }
  return found;
}

fs::path source_root() {
  const char* dir = std::getenv("ROCKFRAC_SOURCE_DIR");
  return dir ? fs::path(dir) : fs::path(ROCKFRAC_SOURCE_DIR);
}

bool is_project_path(const std::string& target) {
  const std::string top = top_folder(target);
  return target.find('/') != std::string::npos &&
         (top == "engine" || top == "render" || top == "app");
}

// "app/run/run_loop.cpp:39 includes "render/x.h": <reason>"
std::string where(const Include& inc, const std::string& reason) {
  return inc.file + ":" + std::to_string(inc.line) + " includes \"" + inc.target + "\": " + reason;
}

std::vector<std::string> broken_rules(const fs::path& root) {
  std::vector<std::string> broken;
  for (const std::string folder : {"engine", "render", "app"}) {
    for (const Include& inc : includes_under(root, folder)) {
      if (is_project_path(inc.target)) {
        if (const auto reason = broken_include_rule(inc.file, inc.target))
          broken.push_back(where(inc, *reason));
      } else if (inc.quoted && fs::exists(root / fs::path(inc.file).parent_path() / inc.target)) {
        broken.push_back(where(inc, "name project headers from the repository root"));
      }
    }
  }
  return broken;
}

}  // namespace

TEST(IncludeRules, EveryIncludeOfEngineRenderAndAppFollowsTheRules) {
  const std::vector<std::string> broken = broken_rules(source_root());
  std::string list;
  for (const std::string& b : broken) list += "\n  " + b;
  EXPECT_TRUE(broken.empty()) << broken.size() << " includes break the rules:" << list;
}

TEST(IncludeRules, TheScanReadsTheTree) {
  // Guards against a vacuous pass (a wrong root, a regex that matches nothing).
  const fs::path root = source_root();
  for (const std::string folder : {"engine", "render", "app"}) {
    int project_includes = 0;
    for (const Include& inc : includes_under(root, folder))
      project_includes += is_project_path(inc.target) ? 1 : 0;
    EXPECT_GT(project_includes, 20) << folder << "/";
  }
  for (const auto& [room, rules] : app_room_rules())
    EXPECT_TRUE(fs::is_directory(root / "app" / room)) << "app/" << room << "/";
}

TEST(IncludeRules, EngineAndRenderAreBlindToEachOtherAndToApp) {
  EXPECT_TRUE(broken_include_rule("engine/step.cpp", "render/frame.h"));
  EXPECT_TRUE(broken_include_rule("engine/step.cpp", "app/run/run_loop.h"));
  EXPECT_TRUE(broken_include_rule("render/frame.cpp", "engine/state.h"));
  EXPECT_TRUE(broken_include_rule("render/frame.cpp", "app/sys/atomic_file.h"));
  EXPECT_FALSE(broken_include_rule("engine/step.cpp", "engine/state.h"));
  EXPECT_FALSE(broken_include_rule("render/frame.cpp", "render/png_io.h"));
}

TEST(IncludeRules, RoomsIncludeOnlyTheRoomsOfTheTable) {
  EXPECT_TRUE(broken_include_rule("app/sys/process.cpp", "app/config/scenario.h"));
  EXPECT_TRUE(broken_include_rule("app/sys/process.cpp", "render/frame.h"));
  EXPECT_TRUE(broken_include_rule("app/config/scenario.cpp", "app/run/frame_schedule.h"));
  EXPECT_TRUE(broken_include_rule("app/config/scenario.cpp", "render/renderer.h"));
  EXPECT_TRUE(broken_include_rule("app/run/run_loop.cpp", "app/cli/cli.h"));
  EXPECT_TRUE(broken_include_rule("app/run/run_loop.cpp", "app/live/live_view.h"));
  EXPECT_TRUE(broken_include_rule("app/run/run_loop.cpp", "app/study/report.h"));
  EXPECT_TRUE(broken_include_rule("app/study/report.cpp", "app/live/live_server.h"));
  EXPECT_TRUE(broken_include_rule("app/run_loop.cpp", "engine/state.h"));   // not in a room
  EXPECT_TRUE(broken_include_rule("app/attic/old.cpp", "engine/state.h"));  // unknown room
  EXPECT_FALSE(broken_include_rule("app/sys/atomic_file.cpp", "render/file_target.h"));
  EXPECT_FALSE(broken_include_rule("app/config/scenario.cpp", "app/sys/atomic_file.h"));
  EXPECT_FALSE(broken_include_rule("app/config/units.cpp", "render/format.h"));  // si_prefixes
  EXPECT_FALSE(broken_include_rule("app/run/run_loop.cpp", "app/cli/requests.h"));
  EXPECT_FALSE(broken_include_rule("app/live/live_view.cpp", "app/run/run_loop.h"));
  EXPECT_FALSE(broken_include_rule("app/study/report.cpp", "app/run/run_summary.h"));
  EXPECT_FALSE(broken_include_rule("app/cli/commands.cpp", "app/live/live_server.h"));
}

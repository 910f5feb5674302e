#include "app/run/run_folder.h"

#include <algorithm>
#include <array>
#include <system_error>

#include "app/run/run_summary.h"
#include "app/sys/atomic_file.h"

namespace rockfrac::app {

namespace fs = std::filesystem;

namespace {

enum class OutputKind { none, file, folder };

constexpr std::array<const char*, 9> kOutputFiles = {
    "curves.csv",    "summary.json",  "checkpoint.bin", "states.pvd", "ffmpeg.log",
    "animation.mp4", "animation.gif", "live.json",      "live.png"};
constexpr std::array<const char*, 3> kOutputFolders = {"frames", "vtk", "previous"};

bool has_digits_only(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

bool starts_ends(const std::string& s, const std::string& prefix, const std::string& suffix) {
  return s.size() > prefix.size() + suffix.size() && s.rfind(prefix, 0) == 0 &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// animation_<field>.mp4: the animations of the fields after the first.
bool is_field_animation(const std::string& name) { return starts_ends(name, "animation_", ".mp4"); }

OutputKind output_kind(const std::string& name) {
  for (const char* f : kOutputFiles)
    if (name == f) return OutputKind::file;
  if (is_field_animation(name)) return OutputKind::file;
  for (const char* f : kOutputFolders)
    if (name == f) return OutputKind::folder;
  return OutputKind::none;
}

// <field>_NNNNN.png in frames/, state_NNNNN.vtu in vtk/ (NNNNN: five digits or more).
bool is_numbered(const std::string& name, const std::string& extension) {
  if (name.size() <= extension.size() ||
      name.compare(name.size() - extension.size(), extension.size(), extension) != 0)
    return false;
  const std::string stem = name.substr(0, name.size() - extension.size());
  const auto underscore = stem.rfind('_');
  if (underscore == std::string::npos || underscore == 0) return false;
  const std::string digits = stem.substr(underscore + 1);
  return digits.size() >= 5 && has_digits_only(digits);
}

bool belongs_in(const std::string& folder, const fs::path& entry) {
  const std::string name = entry.filename().string();
  if (is_temporary_file(entry)) return true;
  if (folder == "frames") return is_numbered(name, ".png");
  if (folder == "vtk") return starts_ends(name, "state_", ".vtu") && is_numbered(name, ".vtu");
  // previous/: what archive_outputs moves there (app/run/run_loop_reload.cpp)
  for (const char* archived : {"frames", "vtk", "curves.csv", "states.pvd", "checkpoint.bin"})
    if (name == archived) return true;
  return false;
}

std::string kind_text(fs::file_type type) {
  switch (type) {
    case fs::file_type::regular:
      return "a file";
    case fs::file_type::directory:
      return "a folder";
    case fs::file_type::symlink:
      return "a symbolic link";
    default:
      return "a special file";
  }
}

// What the output kind needs: regular files and real folders (never links).
bool kind_matches(OutputKind kind, fs::file_type type) {
  return kind == OutputKind::file ? type == fs::file_type::regular
                                  : type == fs::file_type::directory;
}

bool has_rockfrac_summary(const fs::path& dir) {
  std::error_code ec;
  if (fs::symlink_status(dir / "summary.json", ec).type() != fs::file_type::regular) return false;
  try {
    read_run_summary(dir / "summary.json");
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

void check_folder_contents(const fs::path& folder) {
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(folder, ec))
    if (!belongs_in(folder.filename().string(), e.path()))
      throw RunFolderProblem(e.path().string() +
                             " was not made by rockfrac, which writes only its own files in " +
                             folder.string() + ": move it away or choose another --out");
}

}  // namespace

void check_run_folder(const fs::path& dir, bool fresh) {
  std::error_code ec;
  const bool run_folder = has_rockfrac_summary(dir);
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const OutputKind kind = output_kind(name);
    if (kind == OutputKind::none) continue;
    const fs::file_type type = e.symlink_status(ec).type();
    if (!kind_matches(kind, type))
      throw RunFolderProblem(e.path().string() + " is " + kind_text(type) + ", where rockfrac " +
                             "writes its " + (kind == OutputKind::file ? "file " : "folder ") +
                             name +
                             "; rockfrac does not replace what it did not make: move it "
                             "away or choose another --out");
    if (fresh && !run_folder)
      throw RunFolderProblem(
          e.path().string() + " exists, and " + dir.string() +
          " is not a rockfrac run folder (it has no rockfrac summary.json): a new run would "
          "replace it; move it away or choose another --out");
    if (kind == OutputKind::folder) check_folder_contents(e.path());
  }
}

void remove_run_outputs(const fs::path& dir) {
  std::error_code ec;
  std::vector<fs::path> doomed;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name != "previous" && output_kind(name) != OutputKind::none) doomed.push_back(e.path());
  }
  for (const fs::path& p : doomed) fs::remove_all(p, ec);  // checked: only our own entries
  remove_temporary_files(dir);
}

std::vector<std::string> list_run_outputs(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const OutputKind kind = output_kind(name);
    if (kind == OutputKind::none || !kind_matches(kind, e.symlink_status(ec).type())) continue;
    if (kind == OutputKind::file) {
      names.push_back(name);
      continue;
    }
    int files = 0;
    for (const fs::directory_entry& inner : fs::directory_iterator(e.path(), ec))
      files += inner.is_regular_file(ec) && !is_temporary_file(inner.path());
    names.push_back(name + "/ (" + std::to_string(files) + " files)");
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace rockfrac::app

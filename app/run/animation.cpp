#include "app/run/animation.h"

#include <system_error>

#include "app/sys/atomic_file.h"
#include "app/sys/process.h"
#include "engine/format.h"

namespace rockfrac::app {

namespace fs = std::filesystem;

namespace {

int frame_count(const fs::path& frames, const std::string& field) {
  int n = 0;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(frames, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(field + "_", 0) == 0 && e.path().extension() == ".png" &&
        !is_temporary_file(e.path()))
      ++n;
  }
  return n;
}

// Runs ffmpeg into a temporary file and renames it onto `target`; "" or the failure
// (kInterrupted when `interrupted` stopped it).
const std::string kInterrupted = "interrupted";

std::string encode(const std::string& ffmpeg, const fs::path& dir, const std::string& field,
                   double fps, const std::vector<std::string>& output_args,
                   const std::string& format, const std::string& target,
                   const std::function<bool()>& interrupted) {
  const fs::path final_path = dir / target;
  const fs::path temporary = temporary_path(final_path);
  std::vector<std::string> argv = {ffmpeg,
                                   "-y",
                                   "-loglevel",
                                   "error",
                                   "-framerate",
                                   format_number(fps),
                                   "-pattern_type",
                                   "glob",
                                   "-i",
                                   (dir / "frames" / (field + "_*.png")).string()};
  argv.insert(argv.end(), output_args.begin(), output_args.end());
  argv.insert(argv.end(), {"-f", format, temporary.string()});
  std::string error;
  const int code = run_process(argv, dir / "ffmpeg.log", error, interrupted);
  std::error_code ec;
  if (code != 0) {
    fs::remove(temporary, ec);
    if (code == process_stopped) return kInterrupted;
    return code < 0 ? error
                    : "ffmpeg exited with " + std::to_string(code) + " for " + target + " (see " +
                          (dir / "ffmpeg.log").string() + ")";
  }
  fs::rename(temporary, final_path, ec);
  if (ec) {
    fs::remove(temporary, ec);
    return "cannot rename " + temporary.string() + ": " + ec.message();
  }
  return "";
}

}  // namespace

bool ffmpeg_available(const std::string& ffmpeg, const std::function<bool()>& interrupted) {
  std::string error;
  return !ffmpeg.empty() && run_process({ffmpeg, "-version"}, "/dev/null", error, interrupted) == 0;
}

AnimationResult make_animations(const fs::path& dir, const std::vector<std::string>& fields,
                                double fps, const std::string& ffmpeg,
                                const std::function<bool()>& interrupted) {
  AnimationResult result;
  const bool available = ffmpeg_available(ffmpeg, interrupted);
  if (interrupted && interrupted()) {
    result.interrupted = true;
    return result;
  }
  if (!available) {
    result.note = "ffmpeg is not installed (`" + (ffmpeg.empty() ? "ffmpeg" : ffmpeg) +
                  " -version` failed): no animation; the PNG frames are in " +
                  (dir / "frames").string();
    return result;
  }
  // even sizes for yuv420p even if the frames were not (ffmpeg would crop silently)
  const std::vector<std::string> mp4 = {"-vf",       "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                        "-c:v",      "libx264",
                                        "-pix_fmt",  "yuv420p",
                                        "-crf",      "18",
                                        "-preset",   "veryfast",
                                        "-movflags", "+faststart"};
  const std::vector<std::string> gif = {
      "-vf", "scale='min(480,iw)':-2:flags=lanczos,split[a][b];[a]palettegen[p];[b][p]paletteuse"};
  std::vector<std::string> problems;
  bool first = true;
  for (const std::string& field : fields) {
    if (frame_count(dir / "frames", field) < 2) continue;
    std::vector<std::pair<std::string, std::string>> jobs;  // target, format
    if (first) {
      jobs = {{"animation.mp4", "mp4"}, {"animation.gif", "gif"}};
    } else {
      jobs = {{"animation_" + field + ".mp4", "mp4"}};
    }
    first = false;
    if (result.interrupted) break;
    for (const auto& [target, format] : jobs) {
      const std::string problem =
          encode(ffmpeg, dir, field, fps, format == "gif" ? gif : mp4, format, target, interrupted);
      if (problem == kInterrupted) {
        result.interrupted = true;
        break;
      }
      if (problem.empty())
        result.written.push_back(target);
      else
        problems.push_back(problem);
    }
  }
  for (const std::string& p : problems) result.note += (result.note.empty() ? "" : "; ") + p;
  return result;
}

}  // namespace rockfrac::app

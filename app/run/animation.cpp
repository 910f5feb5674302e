#include "app/run/animation.h"

#include <algorithm>
#include <system_error>
#include <thread>

#include "app/sys/atomic_file.h"
#include "app/sys/process.h"
#include "engine/format.h"

namespace rockfrac::app {

namespace fs = std::filesystem;
using namespace animation_detail;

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

// H.264 at CRF 18, padded to even sizes for yuv420p even if the frames were not (ffmpeg
// would crop silently). Preset superfast: on the main job's frames about 20 % less CPU than
// veryfast and a higher SSIM against the frames (0.99955 against 0.99912) at CRF 18, in a
// file twice as large (0.38 against 0.20 MB; docs/performance.md "Frames").
Output mp4_output(std::string target) {
  return {std::move(target),
          "pad=ceil(iw/2)*2:ceil(ih/2)*2",
          {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "18", "-preset", "superfast",
           "-movflags", "+faststart", "-f", "mp4"}};
}

// At most 480 px wide (area averaging: the box filter of a downscale, cheaper than lanczos and
// as sharp at this ratio), one palette for the whole animation, ordered (Bayer) dithering, which
// does not flicker from frame to frame as error diffusion does (docs/performance.md "Frames").
Output gif_output(std::string target) {
  return {std::move(target),
          "scale='min(480,iw)':-2:flags=area,split[a][b];[a]palettegen[p];"
          "[b][p]paletteuse=dither=bayer:bayer_scale=5",
          {"-f", "gif"}};
}

// Renames a finished job's temporaries onto their names, or removes them; what went wrong
// into `problems`.
void settle(const fs::path& dir, const EncodeJob& job, int code, const std::string& start_error,
            AnimationResult& result, std::vector<std::string>& problems) {
  std::error_code ec;
  for (const Output& out : job.outputs) {
    const fs::path final_path = dir / out.target;
    const fs::path temporary = temporary_path(final_path);
    if (code != 0) {
      fs::remove(temporary, ec);
      continue;
    }
    fs::rename(temporary, final_path, ec);
    if (!ec) {
      result.written.push_back(out.target);
      continue;
    }
    problems.push_back("cannot rename " + temporary.string() + ": " + ec.message());
    fs::remove(temporary, ec);
  }
  if (code == process_stopped) result.interrupted = true;
  if (code == 0 || code == process_stopped) return;
  std::string targets;
  for (const Output& out : job.outputs) targets += (targets.empty() ? "" : " and ") + out.target;
  problems.push_back(code < 0 ? start_error
                              : "ffmpeg exited with " + std::to_string(code) + " for " +
                                    targets + " (see " + (dir / "ffmpeg.log").string() + ")");
}

}  // namespace

namespace animation_detail {

std::vector<std::string> frame_files_input(const fs::path& dir, const std::string& field,
                                           double fps) {
  return {"-framerate", format_number(fps), "-pattern_type", "glob",
          "-i",         (dir / "frames" / (field + "_*.png")).string()};
}

std::vector<std::string> encode_command(const std::string& ffmpeg, const fs::path& dir,
                                        const std::vector<std::string>& input,
                                        const EncodeJob& job) {
  std::vector<std::string> argv = {ffmpeg, "-y", "-loglevel", "error"};
  argv.insert(argv.end(), input.begin(), input.end());
  const std::size_t n = job.outputs.size();
  std::string graph = "[0:v]";
  if (n > 1) {
    graph += "split=" + std::to_string(n);
    for (std::size_t k = 0; k < n; ++k) graph += "[in" + std::to_string(k) + "]";
    graph += ";";
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (n > 1) graph += "[in" + std::to_string(k) + "]";
    graph += job.outputs[k].chain + "[out" + std::to_string(k) + "]";
    if (k + 1 < n) graph += ";";
  }
  argv.insert(argv.end(), {"-filter_complex", graph});
  for (std::size_t k = 0; k < n; ++k) {
    argv.insert(argv.end(), {"-map", "[out" + std::to_string(k) + "]"});
    argv.insert(argv.end(), job.outputs[k].options.begin(), job.outputs[k].options.end());
    argv.push_back(temporary_path(dir / job.outputs[k].target).string());
  }
  return argv;
}

std::vector<EncodeJob> encode_jobs(const std::vector<std::string>& fields) {
  std::vector<EncodeJob> jobs;
  bool first = true;
  for (const std::string& field : fields) {
    if (first)
      jobs.push_back({field, {mp4_output("animation.mp4"), gif_output("animation.gif")}});
    else
      jobs.push_back({field, {mp4_output("animation_" + field + ".mp4")}});
    first = false;
  }
  return jobs;
}

AnimationResult settle_jobs(const fs::path& dir, const std::vector<EncodeJob>& jobs,
                            const std::vector<int>& codes,
                            const std::vector<std::string>& start_errors) {
  AnimationResult result;
  std::vector<std::string> problems;
  for (std::size_t i = 0; i < jobs.size(); ++i)
    settle(dir, jobs[i], codes[i], start_errors[i], result, problems);
  for (const std::string& p : problems) result.note += (result.note.empty() ? "" : "; ") + p;
  return result;
}

}  // namespace animation_detail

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
  // the first field's job gives animation.mp4 and .gif; a field with fewer than two frames none
  std::vector<EncodeJob> jobs = encode_jobs(fields);
  std::erase_if(jobs, [&](const EncodeJob& job) { return frame_count(dir / "frames", job.field) < 2; });
  std::vector<std::vector<std::string>> commands;
  for (const EncodeJob& job : jobs)
    commands.push_back(encode_command(ffmpeg, dir, frame_files_input(dir, job.field, fps), job));
  // side by side, one per core: the solver is done, and one encoder alone leaves a core idle
  // for much of its time (docs/performance.md "Frames")
  const std::size_t parallel = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::string> start_errors;
  const std::vector<int> codes =
      run_processes(commands, dir / "ffmpeg.log", parallel, start_errors, interrupted);
  return settle_jobs(dir, jobs, codes, start_errors);
}

}  // namespace rockfrac::app

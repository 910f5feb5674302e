// animation.mp4 / animation.gif from the PNG frames, with ffmpeg when it is installed
// (tooling.md section 6): H.264, yuv420p (frame sizes are even by the schema), CRF 18; the
// GIF is scaled to at most 480 px wide (area averaging) with a palette of its own and ordered
// dithering. The first field of output.fields gives animation.mp4 and animation.gif (one
// ffmpeg process decodes its frames once for both), every other field animation_<field>.mp4;
// the processes run side by side, one per core. Encoders write to temporary names that are
// renamed when complete; an interrupt kills every running encoder and removes its temporaries,
// so an animation under its final name is always whole.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace rockfrac::app {

struct AnimationResult {
  std::vector<std::string> written;  // file names in the run folder
  std::string note;                  // why something was skipped or failed; "" if none
  bool interrupted = false;          // `interrupted` said true: the rest was not made
};

// `fields` in output order; frames are frames/<field>_NNNNN.png in `run_dir`. ffmpeg's
// output goes to run_dir/ffmpeg.log. `interrupted` is asked every 20 ms while ffmpeg runs
// (app/sys/process.h run_processes); once it says true, the running encoders are killed,
// their temporaries removed and no further one started (animations an encoder finished
// before stay: they are complete).
// Never throws: problems are reported in the note.
AnimationResult make_animations(const std::filesystem::path& run_dir,
                                const std::vector<std::string>& fields, double fps,
                                const std::string& ffmpeg,
                                const std::function<bool()>& interrupted);

// The pieces make_animations shares with the animation stream (app/run/animation_stream.h).
namespace animation_detail {

// One file an encoder writes: its name in the run folder, ffmpeg's filter chain from the
// decoded frames to it, and its output options.
struct Output {
  std::string target;
  std::string chain;
  std::vector<std::string> options;
};

// One ffmpeg process: the frames of one field decoded once, split to every output.
struct EncodeJob {
  std::string field;
  std::vector<Output> outputs;
};

// One job per field, in order: the first gives animation.mp4 and animation.gif, every other
// animation_<field>.mp4.
std::vector<EncodeJob> encode_jobs(const std::vector<std::string>& fields);

// ffmpeg's input options for the PNG files frames/<field>_*.png of `dir`, in name order.
std::vector<std::string> frame_files_input(const std::filesystem::path& dir,
                                           const std::string& field, double fps);

// The ffmpeg command of `job`: `input` (the options up to and with -i), one decode split to
// every output, each written to its temporary_path in `dir`.
std::vector<std::string> encode_command(const std::string& ffmpeg,
                                        const std::filesystem::path& dir,
                                        const std::vector<std::string>& input,
                                        const EncodeJob& job);

// After the encoders of `jobs` ended with `codes` (exit codes, process_stopped, or -1 with
// start_errors[i]): each job's temporaries renamed onto their names (code 0) or removed; what
// went wrong in the note, an interrupt in `interrupted`.
AnimationResult settle_jobs(const std::filesystem::path& dir, const std::vector<EncodeJob>& jobs,
                            const std::vector<int>& codes,
                            const std::vector<std::string>& start_errors);

}  // namespace animation_detail

// Whether `ffmpeg -version` runs (false also when `interrupted` stopped it).
bool ffmpeg_available(const std::string& ffmpeg, const std::function<bool()>& interrupted = {});

}  // namespace rockfrac::app

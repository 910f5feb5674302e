// What rockfrac owns in a run folder, and the rule that keeps it from writing over, or
// deleting, anything it did not make (docs/usage.md "What rockfrac writes in DIR").
//
// The run outputs have fixed names and kinds: the files curves.csv, summary.json,
// checkpoint.bin, states.pvd, ffmpeg.log, animation.mp4, animation.gif,
// animation_<field>.mp4, live.json and live.png (the live view, app/live/live_view.h); the folders frames/ (<field>_NNNNN.png), vtk/ (state_NNNNN.vtu) and
// previous/ (the outputs a --watch restart replaced); temporaries "<name>.tmp-<pid>" of the
// atomic writers. Every other name in the folder is the user's and is never touched.
//
// A run refuses to start (exit 2, the message names the path) when
//   - an output name is taken by an entry of another kind (a file named `frames`, a folder
//     or a symbolic link named `summary.json`), or
//   - a fresh run would replace output names in a folder that is not a run folder: one
//     without a rockfrac summary.json (every run writes one before any other output, status
//     "running" until its end), or
//   - frames/, vtk/ or previous/ hold entries that rockfrac does not write there.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace rockfrac::app {

// A run folder that holds something rockfrac did not make; the message names the path.
class RunFolderProblem : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws RunFolderProblem for entries of the wrong kind, or foreign entries inside
// frames/, vtk/ and previous/. With `fresh` (a new run, which replaces the outputs), also
// for any output name in a folder without a rockfrac summary.json.
void check_run_folder(const std::filesystem::path& dir, bool fresh);

// Removes the outputs of an earlier run (after check_run_folder(dir, true)); previous/ is
// kept (a --watch restart replaces it).
void remove_run_outputs(const std::filesystem::path& dir);

// The outputs in dir, sorted: file names, and "frames/ (N files)" for folders. Only entries
// that exist, are of their kind and are not temporaries.
std::vector<std::string> list_run_outputs(const std::filesystem::path& dir);

}  // namespace rockfrac::app

// The animations encoded while the run goes: one ffmpeg per field (the jobs and outputs of
// make_animations, app/run/animation.h), started with the run at nice 19 and fed each PNG frame
// through a pipe as soon as the frame writer has it on disk, so that the encoding uses the
// cores' idle moments between the solver's OpenMP barriers instead of running after the last
// step (docs/performance.md "Frames"). The PNG files stay the record: the encoders write to
// temporary names, renamed only when every frame of the finished run went through and ffmpeg
// ended well; a restart, an interrupt, a failure or a crash (the kernel kills the encoders
// with their parent) leaves no animation under its final name, and make_animations can make
// them from the PNGs afterwards (--resume does).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/run/animation.h"
#include "app/sys/process.h"

namespace rockfrac::app {

// The nice value of the streaming encoders: they take what the solver leaves.
inline constexpr int kStreamEncoderNice = 19;

class AnimationStream {
 public:
  // Starts the encoders of `fields` (frames/<field>_NNNNN.png in `dir`, at `fps`); their
  // messages go to dir/ffmpeg.log. Returns nullptr when one cannot be started (ffmpeg empty or
  // not in PATH): the animations are then made from the PNGs at the end, as without a stream.
  static std::unique_ptr<AnimationStream> start(const std::filesystem::path& dir,
                                                const std::vector<std::string>& fields,
                                                double fps, const std::string& ffmpeg);
  // Unless finish() ran: kills the encoders with their process groups, reaps them and removes
  // their temporaries.
  ~AnimationStream();
  AnimationStream(const AnimationStream&) = delete;
  AnimationStream& operator=(const AnimationStream&) = delete;

  // Frame `frame` of fields[field], as written to its file. Any thread (the frame writer's
  // workers), any order: each encoder is fed its frames in frame order. A frame given twice
  // (the run drew it again) spoils the stream.
  void add(std::size_t field, std::int64_t frame, std::string png);

  // Whether the stream encodes these fields at this rate (live keys may have changed them).
  bool encodes(const std::vector<std::string>& fields, double fps) const;

  // The run is complete with frames 0 .. frames - 1 of every field added: closes the pipes and
  // waits for the encoders, asking `interrupted` every 20 ms (true: they are killed, their
  // temporaries removed, result.interrupted). nullopt, with every temporary removed, when the
  // stream did not get exactly those frames, fewer than two, or an encoder failed: make the
  // animations from the PNG files then (make_animations).
  std::optional<AnimationResult> finish(std::int64_t frames,
                                        const std::function<bool()>& interrupted);

 private:
  struct Feed {
    animation_detail::EncodeJob job;
    PipedProcess encoder;
    std::map<std::int64_t, std::string> waiting;  // frames not yet written, by number
    std::int64_t next = 0;                        // the frame the encoder reads next
    bool spoiled = false;  // a frame came twice, or the pipe failed
    std::thread feeder;
  };

  AnimationStream(std::filesystem::path dir, std::vector<std::string> fields, double fps);
  void feed(Feed& f);                  // a feeder thread: waiting frames into the pipe
  void begin_closing();                  // no frame comes after those waiting: feeders drain
  void close_feeds(bool kill_encoders);  // ends the feeders (and the encoders)
  std::vector<int> reap(const std::function<bool()>& interrupted);
  // The solver is done: the encoders' threads back to this thread's nice value, so that the
  // rest of the encoding does not wait behind other programs' work. Only where the system
  // allows it (root, or RLIMIT_NICE); elsewhere they stay at kStreamEncoderNice.
  void raise_encoders_priority() const;
  void remove_temporaries() const;

  const std::filesystem::path dir_;
  const std::vector<std::string> fields_;
  const double fps_;
  std::vector<std::unique_ptr<Feed>> feeds_;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool closing_ = false;
  bool finished_ = false;
};

}  // namespace rockfrac::app

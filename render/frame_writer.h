// Writes PNG frames on a pool of worker threads, so that encoding overlaps the next simulation
// step and render (docs/performance.md "Frames": a 1024 x 1024 frame of the main job takes
// about 5-8 ms to encode).
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/image.h"

namespace rockfrac::render {

// Worker threads of the main job's writer, chosen by measurement (docs/performance.md
// "Frames": 0, 1 and 2 workers against the solver's two OpenMP threads).
inline constexpr std::size_t kDefaultFrameWorkers = 1;

class AsyncFrameWriter {
 public:
  // At most queue_capacity frames wait for a worker; submit() blocks while the queue is full,
  // which bounds the memory held (a 1024 x 1024 frame is 3.1 MB) to queue_capacity + workers
  // frames. workers = 0 encodes in submit() itself, on the caller's thread. Each file is
  // encoded on its own, so its bytes do not depend on the number of workers.
  explicit AsyncFrameWriter(std::size_t queue_capacity = 4,
                            std::size_t workers = kDefaultFrameWorkers);
  // Finishes every queued frame, then stops the workers. Errors not yet reported by flush()
  // are lost here (a destructor cannot throw); call flush() first to see them.
  ~AsyncFrameWriter();
  AsyncFrameWriter(const AsyncFrameWriter&) = delete;
  AsyncFrameWriter& operator=(const AsyncFrameWriter&) = delete;

  // What a worker hands on after a frame is on disk: the file's PNG bytes (app/run's
  // animation stream feeds them to ffmpeg). Called on a worker thread, in no set order
  // between frames, before flush() returns; not called for a frame that failed.
  using Written = std::function<void(std::string png)>;

  // Queues image for write_png(path, image) (atomic: temporary file, then rename), then
  // `then` (if any) with the bytes written.
  void submit(std::string path, Image image, Written then = {});
  // Waits until every submitted frame is on disk. Throws std::runtime_error with the failure
  // of the earliest submitted frame that failed since the last flush (the message names the
  // file); the other frames are still written.
  void flush();
  std::size_t frames_written() const;
  std::size_t workers() const;

 private:
  struct Job {
    std::uint64_t sequence;  // submission order, for the choice of the error reported
    std::string path;
    Image image;
    Written then;
  };
  void run();
  void encode(const Job& job);  // write_png, then the count and the error under the lock

  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  std::size_t busy_ = 0;  // workers encoding now
  bool stopping_ = false;
  std::uint64_t submitted_ = 0;
  std::size_t written_ = 0;
  std::string first_error_;
  std::uint64_t first_error_sequence_ = 0;
  std::vector<std::thread> workers_;  // last: they start after every other member is built
};

}  // namespace rockfrac::render

// Writes PNG frames on a worker thread so encoding (about 14 ms at 1280 x 720, tooling.md
// section 2) overlaps the next simulation step and render.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <string>
#include <thread>

#include "render/image.h"

namespace rockfrac::render {

class AsyncFrameWriter {
 public:
  // At most queue_capacity frames wait for encoding; submit() blocks while the queue is full,
  // which bounds the memory held (a 1280 x 720 frame is 2.8 MB).
  explicit AsyncFrameWriter(std::size_t queue_capacity = 4);
  // Finishes every queued frame, then stops the worker. Errors not yet reported by flush()
  // are lost here (a destructor cannot throw); call flush() first to see them.
  ~AsyncFrameWriter();
  AsyncFrameWriter(const AsyncFrameWriter&) = delete;
  AsyncFrameWriter& operator=(const AsyncFrameWriter&) = delete;

  // Queues image for write_png(path, image) (atomic: temporary file, then rename).
  void submit(std::string path, Image image);
  // Waits until every submitted frame is on disk. Throws std::runtime_error with the first
  // failure since the last flush (the message names the file); later frames are still written.
  void flush();
  std::size_t frames_written() const;

 private:
  struct Job {
    std::string path;
    Image image;
  };
  void run();

  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  bool busy_ = false;
  bool stopping_ = false;
  std::size_t written_ = 0;
  std::string first_error_;
  std::thread worker_;  // last: starts after every other member is built
};

}  // namespace rockfrac::render

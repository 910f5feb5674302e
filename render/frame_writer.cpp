#include "render/frame_writer.h"

#include <stdexcept>

#include "render/png_io.h"

namespace rockfrac::render {

AsyncFrameWriter::AsyncFrameWriter(std::size_t queue_capacity)
    : capacity_(queue_capacity > 0 ? queue_capacity : 1), worker_([this] { run(); }) {}

AsyncFrameWriter::~AsyncFrameWriter() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

void AsyncFrameWriter::submit(std::string path, Image image) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return queue_.size() < capacity_; });
  queue_.push_back({std::move(path), std::move(image)});
  changed_.notify_all();
}

void AsyncFrameWriter::flush() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return queue_.empty() && !busy_; });
  if (!first_error_.empty()) {
    const std::string error = std::move(first_error_);
    first_error_.clear();
    throw std::runtime_error(error);
  }
}

std::size_t AsyncFrameWriter::frames_written() const {
  std::lock_guard lock(mutex_);
  return written_;
}

void AsyncFrameWriter::run() {
  std::unique_lock lock(mutex_);
  while (true) {
    changed_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping, and everything is written
    Job job = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    changed_.notify_all();  // a slot is free for submit()
    lock.unlock();
    std::string error;
    try {
      write_png(job.path, job.image);
    } catch (const std::exception& failure) {
      error = failure.what();
    }
    lock.lock();
    busy_ = false;
    if (error.empty()) ++written_;
    if (!error.empty() && first_error_.empty()) first_error_ = error;
    changed_.notify_all();
  }
}

}  // namespace rockfrac::render

#include "render/frame_writer.h"

#include <stdexcept>

#include "render/png_io.h"

namespace rockfrac::render {

AsyncFrameWriter::AsyncFrameWriter(std::size_t queue_capacity, std::size_t workers)
    : capacity_(queue_capacity > 0 ? queue_capacity : 1) {
  workers_.reserve(workers);
  for (std::size_t k = 0; k < workers; ++k) workers_.emplace_back([this] { run(); });
}

AsyncFrameWriter::~AsyncFrameWriter() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void AsyncFrameWriter::submit(std::string path, Image image, Written then) {
  std::unique_lock lock(mutex_);
  Job job{submitted_++, std::move(path), std::move(image), std::move(then)};
  if (workers_.empty()) {
    lock.unlock();
    encode(job);
    return;
  }
  changed_.wait(lock, [this] { return queue_.size() < capacity_; });
  queue_.push_back(std::move(job));
  changed_.notify_all();
}

void AsyncFrameWriter::flush() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return queue_.empty() && busy_ == 0; });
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

std::size_t AsyncFrameWriter::workers() const { return workers_.size(); }

void AsyncFrameWriter::encode(const Job& job) {
  std::string error;
  try {
    std::string png = encode_png(job.image, job.path);
    write_png_bytes(job.path, png);
    if (job.then) job.then(std::move(png));
  } catch (const std::exception& failure) {
    error = failure.what();
  }
  std::lock_guard lock(mutex_);
  if (error.empty()) {
    ++written_;
  } else if (first_error_.empty() || job.sequence < first_error_sequence_) {
    first_error_ = std::move(error);
    first_error_sequence_ = job.sequence;
  }
}

void AsyncFrameWriter::run() {
  std::unique_lock lock(mutex_);
  while (true) {
    changed_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping, and everything is written
    const Job job = std::move(queue_.front());
    queue_.pop_front();
    ++busy_;
    changed_.notify_all();  // a slot is free for submit()
    lock.unlock();
    encode(job);
    lock.lock();
    --busy_;
    changed_.notify_all();
  }
}

}  // namespace rockfrac::render

#include "render/async_renderer.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <future>
#include <stdexcept>

namespace rockfrac::render {

namespace {

// Linux keeps a nice value per thread: this one's only, never below what it has.
void lower_this_thread_priority(int nice) {
  if (nice <= 0) return;
  errno = 0;
  const int own = getpriority(PRIO_PROCESS, static_cast<id_t>(gettid()));
  if (own == -1 && errno != 0) return;
  setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), std::max(own, nice));
}

}  // namespace

AsyncRenderer::AsyncRenderer(int width, int height, std::size_t queue_capacity, int nice)
    : width_(width), height_(height), capacity_(queue_capacity > 0 ? queue_capacity : 1) {
  std::promise<std::string> started;  // "" once the Renderer exists, else why it does not
  std::future<std::string> outcome = started.get_future();
  thread_ = std::thread([this, nice, &started] {
    run(nice, [&started](std::string error) { started.set_value(std::move(error)); });
  });
  const std::string error = outcome.get();
  if (!error.empty()) {
    thread_.join();
    throw std::runtime_error(error);
  }
}

AsyncRenderer::~AsyncRenderer() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void AsyncRenderer::submit(Frame frame) {
  std::unique_lock lock(mutex_);
  throw_failure();
  changed_.wait(lock, [this] { return queue_.size() < capacity_; });
  queue_.push_back(std::move(frame));
  changed_.notify_all();
}

void AsyncRenderer::flush() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return queue_.empty() && !busy_; });
  throw_failure();
}

void AsyncRenderer::throw_failure() {
  if (failure_.empty()) return;
  const std::string failure = std::move(failure_);
  failure_.clear();
  throw std::runtime_error(failure);
}

void AsyncRenderer::draw(Renderer& renderer, Frame& frame) {
  for (std::size_t k = 0; k < frame.views.size(); ++k) {
    Image image = renderer.render(frame.views[k], frame.overlay ? &*frame.overlay : nullptr);
    if (k < frame.then.size() && frame.then[k]) frame.then[k](std::move(image));
  }
}

void AsyncRenderer::run(int nice, std::function<void(std::string)> started) {
  lower_this_thread_priority(nice);  // before the context: its rasterizer threads inherit it
  std::unique_ptr<Renderer> renderer;
  try {
    renderer = std::make_unique<Renderer>(width_, height_);
  } catch (const std::exception& e) {
    started(*e.what() != '\0' ? e.what() : "the renderer could not be created");
    return;
  }
  started("");  // the constructor's promise is not touched after this
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) break;  // stopping, and everything is drawn
    Frame frame = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    changed_.notify_all();  // a slot is free for submit()
    lock.unlock();
    std::string error;
    try {
      draw(*renderer, frame);
    } catch (const std::exception& e) {
      error = e.what();
    }
    lock.lock();
    if (!error.empty() && failure_.empty()) failure_ = std::move(error);
    busy_ = false;
    changed_.notify_all();
  }
  lock.unlock();
  renderer.reset();  // on the thread that made its context current
}

}  // namespace rockfrac::render

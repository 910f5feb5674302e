// Draws frames on a thread of its own, which owns the Renderer (its offscreen GL context, Dear
// ImGui context and llvmpipe's rasterizer threads), so that the caller goes on with the next
// simulation steps while a frame is drawn (docs/performance.md "Frames": about 10 ms per
// 1024 x 1024 image that the game loop no longer waits for). The images are the Renderer's:
// the same View and Overlay give the same pixels on any thread.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "render/image.h"
#include "render/overlay.h"
#include "render/renderer.h"
#include "render/view.h"

namespace rockfrac::render {

class AsyncRenderer {
 public:
  // One frame: every view drawn with the same overlay (if any), each image handed to the
  // `then` of its view, on the drawing thread, in view order.
  struct Frame {
    std::vector<View> views;
    std::optional<Overlay> overlay;
    std::vector<std::function<void(Image)>> then;  // one per view
  };

  // Starts the drawing thread at nice value `nice` (Linux: setpriority of that thread only; the
  // rasterizer threads it starts inherit it; not lowered below the caller's), which creates the
  // Renderer(width, height). Throws what the Renderer's constructor throws.
  AsyncRenderer(int width, int height, std::size_t queue_capacity, int nice);
  // Draws what is queued, then stops the thread (the Renderer is destroyed on it). Failures
  // not yet reported by flush() are lost here; call flush() first to see them.
  ~AsyncRenderer();
  AsyncRenderer(const AsyncRenderer&) = delete;
  AsyncRenderer& operator=(const AsyncRenderer&) = delete;

  // Queues the frame; blocks while queue_capacity frames wait to be drawn. Throws
  // std::runtime_error with the message of an earlier frame that failed (it is reported once).
  void submit(Frame frame);
  // Waits until every submitted frame is drawn and handed on; throws as submit() does.
  void flush();

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void run(int nice, std::function<void(std::string)> started);
  void draw(Renderer& renderer, Frame& frame);
  void throw_failure();  // with the lock held

  const int width_, height_;
  const std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Frame> queue_;
  bool busy_ = false;
  bool stopping_ = false;
  std::string failure_;
  std::thread thread_;  // last: it starts after every other member is built
};

}  // namespace rockfrac::render

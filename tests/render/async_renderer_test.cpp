// AsyncRenderer (render/async_renderer.h): the images drawn on its thread are the Renderer's,
// pixel for pixel, handed on in submission and view order; a view that fails is reported once
// by flush() with the Renderer's message while the other frames are still drawn; the drawing
// thread runs at the nice value asked for.
#include "render/async_renderer.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/render/render_scenes.h"

namespace rockfrac::render {
namespace {

TEST(AsyncRenderer, DrawsTheRenderersPixelsInOrderOnAThreadAtTheNiceValueAsked) {
  const test::Scene a = test::overlay_scene();
  test::Scene b = test::overlay_scene();
  b.view = test::gap_scene(a.width, a.height).view;  // another view, the same frame size
  b.view.plot_area = a.view.plot_area;
  b.view.color_bar = a.view.color_bar;
  b.view.camera = a.view.camera;
  Renderer direct(a.width, a.height);
  const Image expected_a = direct.render(a.view, &*a.overlay);
  const Image expected_b = direct.render(b.view, &*a.overlay);

  std::mutex mutex;
  std::vector<std::string> order;
  std::vector<Image> images;
  std::vector<int> nice_values;
  auto keep = [&](const std::string& name) {
    return [&, name](Image image) {
      const std::lock_guard lock(mutex);
      order.push_back(name);
      images.push_back(std::move(image));
      nice_values.push_back(getpriority(PRIO_PROCESS, static_cast<id_t>(gettid())));
    };
  };
  {
    AsyncRenderer renderer(a.width, a.height, 1, 19);
    EXPECT_EQ(renderer.width(), a.width);
    EXPECT_EQ(renderer.height(), a.height);
    for (int frame = 0; frame < 3; ++frame) {
      AsyncRenderer::Frame f;
      f.views = {a.view, b.view};
      f.overlay = a.overlay;
      f.then = {keep("a" + std::to_string(frame)), keep("b" + std::to_string(frame))};
      renderer.submit(std::move(f));
    }
    renderer.flush();
    EXPECT_EQ(order, (std::vector<std::string>{"a0", "b0", "a1", "b1", "a2", "b2"}));
  }
  ASSERT_EQ(images.size(), 6u);
  for (std::size_t k = 0; k < images.size(); ++k) {
    EXPECT_EQ(images[k].rgb, (k % 2 == 0 ? expected_a : expected_b).rgb) << order[k];
    EXPECT_EQ(nice_values[k], 19) << order[k];
  }
}

TEST(AsyncRenderer, AFailedViewIsReportedOnceAndTheOthersAreDrawn) {
  const test::Scene scene = test::gap_scene();
  test::Scene broken = scene;
  broken.view.x.pop_back();  // x and y of different lengths: validate_view refuses it
  std::string what_direct;
  try {
    Renderer(scene.width, scene.height).render(broken.view);
  } catch (const std::invalid_argument& e) {
    what_direct = e.what();
  }
  ASSERT_FALSE(what_direct.empty());

  int drawn = 0;
  AsyncRenderer renderer(scene.width, scene.height, 2, 0);
  for (const View* view : std::vector<const View*>{&scene.view, &broken.view, &scene.view}) {
    AsyncRenderer::Frame f;
    f.views = {*view};
    f.then = {[&](Image) { ++drawn; }};
    renderer.submit(std::move(f));
  }
  try {
    renderer.flush();
    ADD_FAILURE() << "flush() did not report the failed view";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), what_direct);
  }
  EXPECT_EQ(drawn, 2);
  EXPECT_NO_THROW(renderer.flush());  // reported once
}

}  // namespace
}  // namespace rockfrac::render

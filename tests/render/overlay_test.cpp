// The headless ImGui overlay: drawn on the first frame, deterministic, and its parts where
// the layout puts them.
#include <gtest/gtest.h>

#include "render/renderer.h"
#include "tests/render/render_scenes.h"

namespace rockfrac::render {
namespace {

// Fraction of the pixels of rect for which pick(pixel) holds.
template <class Pick>
double fraction_in(const Image& image, const PixelRect& r, Pick pick) {
  int hits = 0;
  for (int row = r.y; row < r.y + r.height; ++row) {
    for (int c = r.x; c < r.x + r.width; ++c) hits += pick(image.pixel(c, row)) ? 1 : 0;
  }
  return static_cast<double>(hits) / (r.width * r.height);
}

bool dark(Rgb8 c) { return c.r < 80 && c.g < 80 && c.b < 80; }
bool reddish(Rgb8 c) { return c.r > 200 && c.g < 140 && c.b < 140; }
bool orange(Rgb8 c) { return c.r > 200 && c.g > 110 && c.g < 190 && c.b < 100; }

class OverlayImage : public ::testing::Test {
 protected:
  test::Scene scene_ = test::overlay_scene();
  Renderer renderer_{scene_.width, scene_.height};
  FrameLayout layout_ = frame_layout(scene_.width, scene_.height, true);
};

// Frame 0 already has the panels: ImGui's dark window background fills most of the left
// column (> 70 %: text and the curve take the rest), the error message shows red text,
// and the curve marker is orange somewhere in the panel.
TEST_F(OverlayImage, PanelsAreDrawnOnTheFirstFrame) {
  const Image image = renderer_.render(scene_.view, &*scene_.overlay);
  EXPECT_GT(fraction_in(image, layout_.overlay_panel, dark), 0.7);
  EXPECT_GT(fraction_in(image, layout_.message_line, reddish), 0.005);
  EXPECT_GT(fraction_in(image, layout_.overlay_panel, orange), 0.0002);
  // the plot area keeps the white background around the specimen
  EXPECT_EQ(image.pixel(layout_.plot_area.x + 2, layout_.plot_area.y + layout_.plot_area.height - 3),
            (Rgb8{255, 255, 255}));
}

// Determinism: the same view twice in one renderer, and once in a fresh renderer, gives the
// same bytes (DeltaTime fixed, no imgui.ini, fixed window geometry).
TEST_F(OverlayImage, SameViewGivesIdenticalImages) {
  const Image first = renderer_.render(scene_.view, &*scene_.overlay);
  const Image second = renderer_.render(scene_.view, &*scene_.overlay);
  EXPECT_EQ(first.rgb, second.rgb);
  Renderer fresh(scene_.width, scene_.height);
  EXPECT_EQ(fresh.render(scene_.view, &*scene_.overlay).rgb, first.rgb);
}

// A view without overlay leaves the panel column to the field pass.
TEST_F(OverlayImage, NoOverlayDrawsNoPanels) {
  const Image image = renderer_.render(scene_.view);
  EXPECT_LT(fraction_in(image, layout_.overlay_panel, dark), 0.01);
}

}  // namespace
}  // namespace rockfrac::render

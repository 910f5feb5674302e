#include "render/renderer.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <chrono>
#include <stdexcept>
#include <vector>

#include "render/embedded_shaders.h"
#include "render/gl.h"
#include "render/gl_program.h"
#include "render/imgui_layer.h"
#include "render/splat.h"

namespace rockfrac::render {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Texture units of shaders/field.frag.
constexpr int kFieldUnit = 0, kColoursUnit = 1;

// Headless ImGui settings (style-anchors.md R11, tooling.md section 3): nothing read from or
// written to the working directory, the built-in font, a fixed style and a fixed time step.
ImGuiContext* create_imgui(int width, int height) {
  ImGuiContext* context = ImGui::CreateContext();
  ImGui::SetCurrentContext(context);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  io.DeltaTime = 1.0f / 30.0f;
  io.Fonts->AddFontDefault();
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 0.0f;
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    ImGui::DestroyContext(context);
    throw std::runtime_error("ImGui_ImplOpenGL3_Init failed on the offscreen context");
  }
  return context;
}

}  // namespace

struct Renderer::Impl {
  std::unique_ptr<GlContext> context;  // first: destroyed last
  GlInfo info;
  std::unique_ptr<GlProgram> field_program;
  std::unique_ptr<GlTexture> field_texture, colours_texture;
  GLuint vertex_array = 0;
  ImGuiContext* imgui = nullptr;
  FieldBuffer buffer;
  std::vector<std::uint8_t> readback;  // RGBA, rows bottom-up
  RenderTimings timings;

  Impl(int width, int height) : context(create_offscreen_context(width, height)) {
    info = current_gl_info();
    field_program = std::make_unique<GlProgram>("shaders/field", shader_source_field_vert,
                                                shader_source_field_frag);
    field_texture = std::make_unique<GlTexture>(GL_RG32F, width, height);
    colours_texture = std::make_unique<GlTexture>(GL_RGBA8, kColourTexels, 1);
    glGenVertexArrays(1, &vertex_array);
    check_gl("Renderer setup");
    imgui = create_imgui(width, height);
  }

  ~Impl() {
    context->make_current();
    ImGui::SetCurrentContext(imgui);
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext(imgui);
    glDeleteVertexArrays(1, &vertex_array);
  }

  void upload(const View& view) {
    field_texture->upload(GL_RG, GL_FLOAT, buffer.texels.data());
    const ColourTexture colours = colour_texture(view);
    colours_texture->upload(GL_RGB, GL_UNSIGNED_BYTE, colours.data());
  }

  // Background everywhere by glClear, the field shader only over the rectangles the splat
  // wrote (llvmpipe's cost is per shaded pixel), then the flat rectangles (platens, legend
  // swatches) by scissored clears, which are exact and nearly free.
  void field_pass(const View& view) {
    glViewport(0, 0, context->width(), context->height());
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);
    clear_to(view.background);
    glEnable(GL_SCISSOR_TEST);
    prepare_field_program(view);
    for (const PixelRect& r : buffer.shaded) {
      scissor(r);
      glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    for (const FlatRect& flat : flat_rects(view)) {
      if (flat.rect.width <= 0 || flat.rect.height <= 0) continue;
      scissor(flat.rect);
      clear_to(flat.color);
    }
    glDisable(GL_SCISSOR_TEST);
    check_gl("field pass");
  }

  void scissor(const PixelRect& r) {  // top-down rectangle -> GL rows bottom-up
    glScissor(r.x, context->height() - r.y - r.height, r.width, r.height);
  }

  static void clear_to(Rgb8 c) {
    glClearColor(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }

  void prepare_field_program(const View& view) {
    glUseProgram(field_program->id());
    field_texture->bind(kFieldUnit);
    colours_texture->bind(kColoursUnit);
    glUniform1i(field_program->uniform("field"), kFieldUnit);
    glUniform1i(field_program->uniform("colours"), kColoursUnit);
    glUniform2f(field_program->uniform("value_range"), static_cast<float>(view.scalar.lo),
                static_cast<float>(view.scalar.hi));
    glUniform1i(field_program->uniform("background_slot"), kBackgroundSlot);
    glBindVertexArray(vertex_array);
  }

  void imgui_pass(const View& view, const Overlay* overlay) {
    ImGui::SetCurrentContext(imgui);
    ImGui::GetIO().DeltaTime = 1.0f / 30.0f;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    detail::draw_view_labels(view);
    if (overlay != nullptr) {
      detail::draw_overlay(*overlay, frame_layout(context->width(), context->height(), true));
    }
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    check_gl("ImGui pass");
  }

  // glReadPixels gives rows bottom-up; the image is top-down (the one row flip of render/).
  Image read_frame() {
    const int w = context->width(), h = context->height();
    readback.resize(static_cast<std::size_t>(w) * h * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, readback.data());
    check_gl("glReadPixels");
    Image image(w, h);
    for (int row = 0; row < h; ++row) {
      const std::uint8_t* source = readback.data() + static_cast<std::size_t>(h - 1 - row) * w * 4;
      std::uint8_t* target = image.rgb.data() + image.offset(0, row);
      for (int column = 0; column < w; ++column) {
        target[3 * column] = source[4 * column];
        target[3 * column + 1] = source[4 * column + 1];
        target[3 * column + 2] = source[4 * column + 2];
      }
    }
    return image;
  }
};

Renderer::Renderer(int width, int height) : impl_(std::make_unique<Impl>(width, height)) {}
Renderer::~Renderer() = default;

Image Renderer::render(const View& view, const Overlay* overlay) {
  Impl& s = *impl_;
  validate_view(view, s.context->width(), s.context->height());
  const Clock::time_point start = Clock::now();
  s.buffer.reset(s.context->width(), s.context->height());
  splat_view(view, s.buffer);
  s.timings.splat = seconds_since(start);

  Clock::time_point stage = Clock::now();
  s.context->make_current();
  s.upload(view);
  s.timings.upload = seconds_since(stage);

  stage = Clock::now();
  s.field_pass(view);
  glFinish();
  s.timings.field_pass = seconds_since(stage);

  stage = Clock::now();
  s.imgui_pass(view, overlay);
  glFinish();
  s.timings.imgui = seconds_since(stage);

  stage = Clock::now();
  Image image = s.read_frame();
  s.timings.readback = seconds_since(stage);
  s.timings.total = seconds_since(start);
  return image;
}

int Renderer::width() const { return impl_->context->width(); }
int Renderer::height() const { return impl_->context->height(); }
const GlInfo& Renderer::gl_info() const { return impl_->info; }
const RenderTimings& Renderer::last_timings() const { return impl_->timings; }

}  // namespace rockfrac::render

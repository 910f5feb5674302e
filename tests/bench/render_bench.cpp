// rockfrac_bench_render: frame cost of render/ at the benchmark size of issue 5 (not a ctest).
//
//   build/tests/bench/rockfrac_bench_render [--frames N] [--out DIR] [--spacing-mm DX]
//
// Scene: the Brazilian-disc sample of the defaults (D = 50 mm cut from the N1 lattice of
// dx = 0.4 mm, centre (25.0, 50.2) mm: 12,281 particles) with uniform random scalars, in a
// 1280 x 720 frame with platens, colour bar and the full overlay (a 2000-point curve).
// --spacing-mm refines the lattice (0.2: 49k particles, 0.1: 196k) to show how each way of
// drawing particles scales.
// Reports median, quartiles and extremes of:
//   render      Renderer::render with overlay (splat, upload, field pass, ImGui, readback)
//   png encode  write_png of each rendered frame, on a worker thread
//   GL_POINTS   the alternative the splat replaced: the same particles as square point
//               sprites colour-mapped in the fragment shader (vertex upload + draw + finish)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <future>
#include <random>
#include <string>
#include <vector>

#include "render/figures.h"
#include "render/gl.h"
#include "render/gl_context.h"
#include "render/gl_program.h"
#include "render/png_io.h"
#include "render/renderer.h"

namespace {

using namespace rockfrac::render;
using Clock = std::chrono::steady_clock;

double milliseconds_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

struct Spread {
  double median, q1, q3, min, max;
};

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

Spread spread(const std::vector<double>& v) {
  return {quantile(v, 0.5), quantile(v, 0.25), quantile(v, 0.75),
          *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end())};
}

void print_row(const char* name, const std::vector<double>& ms) {
  const Spread s = spread(ms);
  std::printf("%-28s median %7.2f ms   quartiles %7.2f .. %7.2f   min %7.2f  max %7.2f  (n=%zu)\n",
              name, s.median, s.q1, s.q3, s.min, s.max, ms.size());
}

// The default Brazilian disc: N1 lattice (50 x 100 mm) centres inside D = 50 mm around
// (25.0, 50.2) mm (engine/config.h SampleConfig defaults).
Particles disc_particles(double dx) {
  constexpr double radius = 25e-3, cx = 25.0e-3, cy = 50.2e-3;
  const int nx = static_cast<int>(std::lround(50e-3 / dx));
  const int ny = static_cast<int>(std::lround(100e-3 / dx));
  Particles p;
  p.spacing = dx;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double x = (i + 0.5) * dx, y = (j + 0.5) * dx;
      if (std::hypot(x - cx, y - cy) <= radius + 1e-6 * dx) {
        p.x.push_back(x);
        p.y.push_back(y);
      }
    }
  }
  return p;
}

Overlay bench_overlay() {
  Overlay o;
  o.scenario = "brazilian_disc";
  o.strain_rate = 10.0;
  o.time = 31.4e-6;
  o.nominal_strain = 3.14e-3;
  o.load_name = "Platen force";
  o.load = 12.5e3;
  o.load_unit = "N/m";
  o.curve = {"Force vs displacement", "displacement", "m", "force", "N/m", {}, {}, -1};
  for (int k = 0; k < 2000; ++k) {
    o.curve.x.push_back(1e-7 * k);
    o.curve.y.push_back(1e7 * std::sin(1.2e-3 * k));
  }
  for (int k = 0; k < 12; ++k) o.parameters.push_back({"param_" + std::to_string(k), "1.0 [P]"});
  o.message = "running";
  return o;
}

// GL_POINTS probe: one square sprite of the splat's pixel size per particle.
constexpr const char* kPointsVertex = R"glsl(#version 330 core
layout(location = 0) in vec2 position_ndc;
layout(location = 1) in float value;
uniform float point_size;
out float v_value;
void main() {
  gl_Position = vec4(position_ndc, 0.0, 1.0);
  gl_PointSize = point_size;
  v_value = value;
})glsl";
constexpr const char* kPointsFragment = R"glsl(#version 330 core
uniform sampler2D colour_table;
in float v_value;
out vec4 colour;
void main() {
  int index = int(floor(clamp(v_value, 0.0, 1.0) * 255.0 + 0.5));
  colour = vec4(texelFetch(colour_table, ivec2(index, 0), 0).rgb, 1.0);
})glsl";

std::vector<double> time_gl_points(const View& view, int width, int height, int frames) {
  auto context = create_offscreen_context(width, height);
  GlProgram program("bench points", kPointsVertex, kPointsFragment);
  GlTexture table(GL_RGBA8, 256, 1);
  table.upload(GL_RGB, GL_UNSIGNED_BYTE, colormap_table(view.scalar.colormap).data());
  GLuint vao = 0, vbo = 0;
  glGenVertexArrays(1, &vao);
  glGenBuffers(1, &vbo);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, 3 * sizeof(float),
                        reinterpret_cast<void*>(2 * sizeof(float)));
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glEnable(GL_PROGRAM_POINT_SIZE);
  glUseProgram(program.id());
  table.bind(0);
  glUniform1i(program.uniform("colour_table"), 0);
  glUniform1f(program.uniform("point_size"),
              static_cast<float>(2 * view.splat_radius / view.camera.metres_per_pixel));
  std::vector<float> vertices;
  std::vector<double> ms;
  for (int f = 0; f < frames + 3; ++f) {
    const Clock::time_point start = Clock::now();
    vertices.clear();
    for (std::size_t i = 0; i < view.x.size(); ++i) {
      const PixelPoint p = world_to_pixel(view.camera, view.plot_area, view.x[i], view.y[i]);
      vertices.push_back(static_cast<float>(2 * p.column / width - 1));
      vertices.push_back(static_cast<float>(1 - 2 * p.row / height));
      vertices.push_back(static_cast<float>(view.scalar.values[i]));
    }
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
                 vertices.data(), GL_STREAM_DRAW);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(view.x.size()));
    glFinish();
    if (f >= 3) ms.push_back(milliseconds_since(start));  // 3 warm-up frames (shader JIT)
  }
  check_gl("GL_POINTS probe");
  glDeleteBuffers(1, &vbo);
  glDeleteVertexArrays(1, &vao);
  return ms;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 40;
  double spacing = 0.4e-3;  // dx [m]
  std::filesystem::path out = std::filesystem::temp_directory_path() / "rockfrac_bench_render";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--frames") == 0) frames = std::max(1, std::atoi(argv[i + 1]));
    if (std::strcmp(argv[i], "--out") == 0) out = argv[i + 1];
    if (std::strcmp(argv[i], "--spacing-mm") == 0) spacing = 1e-3 * std::atof(argv[i + 1]);
  }
  std::filesystem::create_directories(out);
  constexpr int kWidth = 1280, kHeight = 720;

  const Particles particles = disc_particles(spacing);
  std::mt19937_64 rng(20140101);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<double> values(particles.x.size());
  for (double& v : values) v = uniform(rng);
  View view = scalar_field_view(particles, values, {"damage D", "", ColorMap::viridis, 0.0, 1.0},
                                {kWidth, kHeight, true, 0.04}, "benchmark disc");
  view.platens = {true, 75.2e-3, 25.2e-3, 1.5e-3, 0.0, 0.0, {84, 104, 138}};
  const Overlay overlay = bench_overlay();

  Renderer renderer(kWidth, kHeight);
  std::printf("rockfrac_bench_render: %zu particles (dx = %g mm), %d x %d, %d frames\n",
              particles.x.size(), 1e3 * spacing, kWidth, kHeight, frames);
  std::printf("GL_RENDERER %s | GL_VERSION %s\n", renderer.gl_info().renderer.c_str(),
              renderer.gl_info().version.c_str());

  for (int f = 0; f < 3; ++f) renderer.render(view, &overlay);  // warm-up (shader JIT, fonts)
  std::vector<double> total, splat, upload, field, imgui, readback, encode;
  std::future<double> pending;  // the previous frame's encode, overlapping this render
  for (int f = 0; f < frames; ++f) {
    Image image = renderer.render(view, &overlay);
    const RenderTimings& t = renderer.last_timings();
    total.push_back(1e3 * t.total);
    splat.push_back(1e3 * t.splat);
    upload.push_back(1e3 * t.upload);
    field.push_back(1e3 * t.field_pass);
    imgui.push_back(1e3 * t.imgui);
    readback.push_back(1e3 * t.readback);
    if (pending.valid()) encode.push_back(pending.get());
    const std::string path = (out / ("frame_" + std::to_string(f % 4) + ".png")).string();
    pending = std::async(std::launch::async, [path, frame = std::move(image)] {
      const Clock::time_point start = Clock::now();
      write_png(path, frame);
      return milliseconds_since(start);
    });
  }
  encode.push_back(pending.get());

  print_row("render with overlay", total);
  print_row("  splat (CPU)", splat);
  print_row("  texture upload", upload);
  print_row("  field pass", field);
  print_row("  ImGui", imgui);
  print_row("  readback + flip", readback);
  print_row("png encode (worker thread)", encode);
  std::vector<double> splat_path(total.size());
  for (std::size_t i = 0; i < total.size(); ++i) splat_path[i] = splat[i] + upload[i] + field[i];
  print_row("particles: splat path", splat_path);
  print_row("particles: GL_POINTS probe", time_gl_points(view, kWidth, kHeight, frames));
  std::printf("frames written to %s\n", out.c_str());
  return 0;
}

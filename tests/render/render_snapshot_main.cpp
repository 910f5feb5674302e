// rockfrac_render_snapshot SCENE OUT.png [WIDTH HEIGHT]: renders one test scene to a PNG and
// prints the number of llvmpipe rasterizer threads of this process, so a test can check that
// LP_NUM_THREADS (read when the first GL context is made) took effect.
#include <dirent.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>

#include "render/png_io.h"
#include "render/renderer.h"
#include "tests/render/render_scenes.h"

namespace {

// Threads of this process named llvmpipe-<k> (/proc/self/task/<tid>/comm).
int llvmpipe_threads() {
  int count = 0;
  DIR* tasks = opendir("/proc/self/task");
  if (tasks == nullptr) return -1;
  while (const dirent* entry = readdir(tasks)) {
    std::ifstream comm(std::string("/proc/self/task/") + entry->d_name + "/comm");
    std::string name;
    if (std::getline(comm, name) && name.rfind("llvmpipe-", 0) == 0) ++count;
  }
  closedir(tasks);
  return count;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && argc != 5) {
    std::fprintf(stderr, "usage: %s SCENE OUT.png [WIDTH HEIGHT]\n", argv[0]);
    return 2;
  }
  try {
    using namespace rockfrac::render;
    const int width = argc == 5 ? std::atoi(argv[3]) : 0;
    const int height = argc == 5 ? std::atoi(argv[4]) : 0;
    const test::Scene scene = test::scene_by_name(argv[1], width, height);
    Renderer renderer(scene.width, scene.height);
    write_png(argv[2], renderer.render(scene.view, scene.overlay ? &*scene.overlay : nullptr));
    std::printf("llvmpipe_threads=%d\n", llvmpipe_threads());
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "rockfrac_render_snapshot: %s\n", error.what());
    return 1;
  }
}

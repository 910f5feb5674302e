// rockfrac: the command-line entry point. Everything but the wiring lives in
// rockfrac_app_lib (app/cli.h) so that tests run the same code in-process.
#include <iostream>

#include "app/cli.h"
#include "render/diff_command.h"

int main(int argc, char** argv) {
  rockfrac::app::CommandHooks hooks;
  // Wired as the parts land (each empty hook makes its command exit with code 3):
  //   hooks.run            = the game loop (app/loop.h)
  //   hooks.specimen       = specimen generation and images
  //   hooks.sweep          = the sweep runner
  //   hooks.bench          = the benchmark driver
  //   hooks.material_point = the damage model's material-point driver (int(int, char**))
  hooks.diff = [](int argc, char** argv) { return rockfrac::render::diff_command(argc, argv); };
  return rockfrac::app::run_cli(argc, argv, hooks, std::cout, std::cerr);
}

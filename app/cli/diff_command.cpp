#include "app/cli/diff_command.h"

#include <cstdio>
#include <exception>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli/options.h"
#include "render/image_diff.h"
#include "render/png_io.h"

namespace rockfrac::app {
using namespace rockfrac::render;
namespace {

const std::vector<OptionSpec>& diff_options() {
  static const std::vector<OptionSpec> options = {
      {"--tolerance", "N",
       "a pixel differs when a channel differs by more than N levels (0 to 255, default 0)"},
      {"--max-fraction", "F",
       "the images match when at most the fraction F of pixels differ (0 to 1, default 0)"},
      {"--diff-image", "OUT", "write a picture of the differences (differing pixels in red)"},
      {"--help", "", "show this help"},
  };
  return options;
}

std::string usage() {
  std::ostringstream text;
  print_command_help(text, "diff", "A.png B.png",
                     "Compares two PNG images of the same size pixel by pixel (RGB, 8 bits per "
                     "channel).",
                     diff_options(),
                     "Exit status: 0 match, 1 differ, 2 bad input (missing file, not a PNG, size "
                     "mismatch).\n");
  return text.str();
}

struct DiffArguments {
  std::string first, second, diff_image;
  DiffTolerance tolerance;
  bool help = false;
};

DiffArguments parse_arguments(const std::vector<std::string>& argv) {
  const ParsedArgs args = parse_options(diff_options(), argv);
  DiffArguments parsed;
  parsed.help = args.has("--help");
  if (parsed.help) return parsed;
  const double levels = real_option(args, "--tolerance", 0, std::pair(0.0, 255.0));
  if (levels != static_cast<int>(levels))
    throw UsageError{"--tolerance " + *args.value("--tolerance") + ": expected an integer"};
  parsed.tolerance.channel_tolerance = static_cast<int>(levels);
  parsed.tolerance.max_fraction =
      real_option(args, "--max-fraction", parsed.tolerance.max_fraction, std::pair(0.0, 1.0));
  parsed.diff_image = args.value("--diff-image").value_or("");
  if (args.positionals.size() != 2)
    throw UsageError{"expected two images, got " + std::to_string(args.positionals.size())};
  parsed.first = args.positionals[0];
  parsed.second = args.positionals[1];
  return parsed;
}

int run_diff(const DiffArguments& args) {
  const Image a = read_png(args.first);
  const Image b = read_png(args.second);
  if (a.width != b.width || a.height != b.height) {
    std::fprintf(stderr, "rockfrac diff: %s is %d x %d but %s is %d x %d\n", args.first.c_str(),
                 a.width, a.height, args.second.c_str(), b.width, b.height);
    return 2;
  }
  Image picture;
  const DiffStats stats =
      diff_images(a, b, args.tolerance, args.diff_image.empty() ? nullptr : &picture);
  if (!args.diff_image.empty()) write_png(args.diff_image, picture);
  std::printf("%s\n", describe(stats).c_str());
  std::printf("tolerance %d levels, max fraction %.4g: %s\n", args.tolerance.channel_tolerance,
              args.tolerance.max_fraction, stats.within ? "match" : "DIFFER");
  return stats.within ? 0 : 1;
}

}  // namespace

int diff_command(int argc, char** argv) {
  const std::vector<std::string> args(argv + (argc > 0 ? 1 : 0), argv + argc);
  try {
    const DiffArguments parsed = parse_arguments(args);
    if (parsed.help) {
      std::fputs(usage().c_str(), stdout);
      return 0;
    }
    return run_diff(parsed);
  } catch (const UsageError& error) {
    std::fprintf(stderr, "rockfrac diff: %s\n%s", error.message.c_str(), usage().c_str());
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "rockfrac diff: %s\n%s", error.what(), usage().c_str());
    return 2;
  }
}

}  // namespace rockfrac::app

#include "render/diff_command.h"

#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/image_diff.h"
#include "render/png_io.h"

namespace rockfrac::render {
namespace {

constexpr const char* kUsage =
    "usage: rockfrac diff A.png B.png [--tolerance N] [--max-fraction F] [--diff-image OUT.png]\n"
    "\n"
    "Compares two PNG images of the same size pixel by pixel (RGB, 8 bits per channel).\n"
    "  --tolerance N       a pixel differs when a channel differs by more than N levels\n"
    "                      (0 to 255, default 0)\n"
    "  --max-fraction F    the images match when at most the fraction F of pixels differ\n"
    "                      (0 to 1, default 0)\n"
    "  --diff-image OUT    write a picture of the differences (differing pixels in red)\n"
    "Exit status: 0 match, 1 differ, 2 bad input (missing file, not a PNG, size mismatch).\n";

struct DiffArguments {
  std::string first, second, diff_image;
  DiffTolerance tolerance;
  bool help = false;
};

double parse_number(const std::string& option, const std::string& text, double lo, double hi) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(value >= lo && value <= hi)) {
    char range[64];
    std::snprintf(range, sizeof range, "from %g to %g", lo, hi);
    throw std::invalid_argument(option + " expects a number " + range + ", got '" + text + "'");
  }
  return value;
}

DiffArguments parse_arguments(const std::vector<std::string>& args) {
  DiffArguments parsed;
  std::vector<std::string> files;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const bool takes_value = arg == "--tolerance" || arg == "--max-fraction" ||
                             arg == "--diff-image";
    if (takes_value && i + 1 >= args.size()) throw std::invalid_argument(arg + " needs a value");
    if (arg == "--help" || arg == "-h") {
      parsed.help = true;
    } else if (arg == "--tolerance") {
      const double n = parse_number(arg, args[++i], 0, 255);
      if (n != static_cast<int>(n)) throw std::invalid_argument("--tolerance expects an integer");
      parsed.tolerance.channel_tolerance = static_cast<int>(n);
    } else if (arg == "--max-fraction") {
      parsed.tolerance.max_fraction = parse_number(arg, args[++i], 0, 1);
    } else if (arg == "--diff-image") {
      parsed.diff_image = args[++i];
    } else if (arg.starts_with("--")) {
      throw std::invalid_argument("unknown option " + arg);
    } else {
      files.push_back(arg);
    }
  }
  if (parsed.help) return parsed;
  if (files.size() != 2) {
    throw std::invalid_argument("expected two images, got " + std::to_string(files.size()));
  }
  parsed.first = files[0];
  parsed.second = files[1];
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
      std::fputs(kUsage, stdout);
      return 0;
    }
    return run_diff(parsed);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "rockfrac diff: %s\n%s", error.what(), kUsage);
    return 2;
  }
}

}  // namespace rockfrac::render

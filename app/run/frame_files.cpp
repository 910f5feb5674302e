#include "app/run/frame_files.h"

#include <cstdio>

namespace rockfrac::app {

std::string numbered_file_name(std::string_view stem, std::int64_t frame,
                               std::string_view extension) {
  char number[32];
  std::snprintf(number, sizeof number, "_%05lld", static_cast<long long>(frame));
  return std::string(stem).append(number).append(extension);
}

std::int64_t numbered_file_frame(std::string_view name) {
  const std::size_t underscore = name.rfind('_');
  const std::size_t dot = name.rfind('.');
  if (underscore == std::string_view::npos || dot == std::string_view::npos ||
      dot <= underscore + 1)
    return -1;
  const std::string_view digits = name.substr(underscore + 1, dot - underscore - 1);
  if (digits.find_first_not_of("0123456789") != std::string_view::npos || digits.size() > 18)
    return -1;
  return std::stoll(std::string(digits));
}

std::filesystem::path frame_path(const std::filesystem::path& run_dir, std::string_view field,
                                 std::int64_t frame) {
  return run_dir / "frames" / numbered_file_name(field, frame, ".png");
}

}  // namespace rockfrac::app

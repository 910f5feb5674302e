// The names of a run's numbered files: frames/<field>_NNNNN.png, vtk/state_NNNNN.vtu and the
// report's tiles <run>_damage_NNNNN.png, NNNNN the frame number with at least five digits
// (docs/usage.md "Output folder"). Every writer and reader of those names goes through here.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace rockfrac::app {

// "<stem>_NNNNN<extension>": numbered_file_name("damage", 12, ".png") == "damage_00012.png".
std::string numbered_file_name(std::string_view stem, std::int64_t frame,
                               std::string_view extension);

// The frame number of a file named "<stem>_<digits>.<extension>" (the digits between the last
// '_' and the last '.'), or -1 when the name is not so.
std::int64_t numbered_file_frame(std::string_view name);

// The frame file of a field: DIR/frames/<field>_NNNNN.png.
std::filesystem::path frame_path(const std::filesystem::path& run_dir, std::string_view field,
                                 std::int64_t frame);

}  // namespace rockfrac::app

// What this machine has: the memory available now (MemAvailable of /proc/meminfo) and the
// text of a size. What a scenario will need is app/config/memory_estimate.h.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace rockfrac::app {

// MemAvailable of /proc/meminfo [B]; nullopt when the file or the line is missing.
std::optional<double> available_memory_bytes(
    const std::filesystem::path& meminfo = "/proc/meminfo");

// "81 MB", "39.8 GB".
std::string memory_text(double bytes);

}  // namespace rockfrac::app

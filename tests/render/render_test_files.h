// A fresh scratch folder per test under the test's working directory.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace rockfrac::render::test {

inline std::filesystem::path scratch_folder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path folder =
      std::filesystem::current_path() / "render_scratch" /
      (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

}  // namespace rockfrac::render::test

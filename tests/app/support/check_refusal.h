// `rockfrac check ...` must refuse: exit 2 and every expected piece in stderr (the tests of
// hostile input, input_limits_test.cpp and resources_test.cpp).
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/cli/cli.h"
#include "tests/app/support/test_support.h"

namespace rockfrac::app::test {

inline void expect_check_refuses(const std::vector<std::string>& args,
                                 const std::vector<std::string>& expected) {
  std::vector<std::string> argv = {"check"};
  argv.insert(argv.end(), args.begin(), args.end());
  const CliResult r = run_rockfrac(argv);
  EXPECT_EQ(r.code, exit_usage) << r.err;
  for (const std::string& piece : expected)
    EXPECT_NE(r.err.find(piece), std::string::npos) << r.err;
}

}  // namespace rockfrac::app::test

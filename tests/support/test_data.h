#pragma once

#include <optional>
#include <string>

namespace orc::testing {

// The project's own small fixtures (tests/data), always present.
std::string FixturePath(const std::string& name);

// ../shared/<relative> beside the checkout (or $ORC_SHARED_DIR/<relative>)
// when it exists. A user's fresh clone has no ../shared: tests that need it
// call SHARED_OR_SKIP, which skips with a message saying what is missing.
std::optional<std::string> SharedPath(const std::string& relative);

// A fresh empty folder under the test's temporary directory.
std::string TempDir(const std::string& name);

}  // namespace orc::testing

#define SHARED_OR_SKIP(var, relative)                                                     \
  const auto var##_opt = ::orc::testing::SharedPath(relative);                            \
  if (!var##_opt) {                                                                       \
    GTEST_SKIP() << "../shared/" << (relative)                                            \
                 << " is not present (a fresh clone has no ../shared; set ORC_SHARED_DIR" \
                    " to run this test)";                                                 \
  }                                                                                       \
  const std::string var = *var##_opt

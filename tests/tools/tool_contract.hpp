#pragma once
// The malformed-input contract every tool shares (formats/README.md, "Errors"): exit 65 and one
// stderr line
// "<tool>: frame N at byte B: <reason>".
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "run_process.hpp"

namespace stride::test {

// Exit 65, one stderr line of the form above that contains `reason`.
inline void expectMalformed(const std::string& tool, const ProcessResult& r,
                            const std::string& reason = {}) {
  EXPECT_EQ(r.status, 65) << r.err;
  const auto lines = r.errLines();
  ASSERT_EQ(lines.size(), 1u) << r.err;
  const std::regex form("^" + tool + ": frame [0-9]+ at byte [0-9]+: .+$");
  EXPECT_TRUE(std::regex_match(lines[0], form)) << lines[0];
  EXPECT_NE(lines[0].find(reason), std::string::npos) << lines[0];
}

}  // namespace stride::test

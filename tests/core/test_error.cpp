#include "core/error.hpp"

#include <gtest/gtest.h>

#include "core/diagnostics.hpp"

namespace wearplace {
namespace {

TEST(Error, ExitCodesFollowTheErrorType) {
  EXPECT_EQ(exit_code_of(InputError("bad")), ExitCode::kBadInput);
  EXPECT_EQ(exit_code_of(OutputError("disk full")), ExitCode::kOutputFailed);
  EXPECT_EQ(exit_code_of(InterruptedError()), ExitCode::kInterrupted);
  EXPECT_EQ(exit_code_of(Error(ExitCode::kNoValidLocation, "none")), ExitCode::kNoValidLocation);
  EXPECT_EQ(exit_code_of(std::runtime_error("bug")), ExitCode::kUnexpected);
  EXPECT_EQ(static_cast<int>(ExitCode::kInterrupted), 130);
  EXPECT_EQ(static_cast<int>(ExitCode::kChangeDetected), 5);
}

TEST(Error, ProblemNamesFileLineColumnKeyAndHint) {
  const Problem p{{"study.yaml", 12, 3, "search.spacing"}, "expected a number, got 'abc'", "write metres"};
  EXPECT_EQ(p.to_string(), "study.yaml:12:3: 'search.spacing': expected a number, got 'abc' (write metres)");
  const InputError e(std::vector<Problem>{p, Problem{{"a.csv", 2, 0, {}}, "short row", {}}});
  EXPECT_EQ(e.problems().size(), 2u);
  EXPECT_NE(std::string(e.what()).find("2 problems:"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("a.csv:2: short row"), std::string::npos);
}

TEST(Diagnostics, KeepsWarningsWithTheirPlace) {
  Diagnostics d;
  d.warn({"cell.yaml", 4, 1, "objects[0].units"}, "STL has no units; assumed mm");
  d.note({}, "fine");
  EXPECT_EQ(d.warning_count(), 1u);
  EXPECT_EQ(d.items()[0].to_string(), "warning: cell.yaml:4:1: 'objects[0].units': STL has no units; assumed mm");
}

}  // namespace
}  // namespace wearplace

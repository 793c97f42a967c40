#include "cell/file_checks.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace wearplace {
namespace {

using testing::source_path;
using testing::TempDir;
using testing::write_text;

const char* kHead = "ISO-10303-21;\nHEADER;\nFILE_NAME('n','t',(''),(''),'','','');\nENDSEC;\nDATA;\n";
const char* kTail = "ENDSEC;\nEND-ISO-10303-21;\n";

std::optional<FileProblem> step_with(TempDir& dir, const std::string& data) {
  const std::string file = dir.file("f.step");
  write_text(file, kHead + data + kTail);
  return step_entity_problem(file);
}

// every STEP file the tests read (CAD exports of other projects, OpenCASCADE's and pythonocc's) passes
TEST(FileChecks, RealStepFilesPass) {
  for (const char* f : {"tests/data/cad/test_ocaf.stp", "tests/data/cad/as1-oc-214.stp", "tests/data/cad/eight_cyl.stp"}) {
    SCOPED_TRACE(f);
    const std::optional<FileProblem> p = step_entity_problem(source_path(f));
    EXPECT_FALSE(p) << p->what;
  }
}

TEST(FileChecks, AStepEntityDefinedTwiceIsNamedWithBothLines) {
  TempDir dir("step");
  const std::optional<FileProblem> p = step_with(dir, "#1=A(#2);\n#2 = B('x');\n#3\t=C();\n#2 = D();\n#1 = E();\n#3=F();\n");
  ASSERT_TRUE(p);
  // (lines 6 to 11: the header takes 5; #2's second definition comes first)
  EXPECT_EQ(p->what, "STEP entity #2 is defined twice, on lines 7 and 9 (3 names are defined more than once)");
  const std::optional<FileProblem> fuzz = step_entity_problem(source_path("tests/data/fuzz/step_entity_defined_twice.step"));
  ASSERT_TRUE(fuzz);
  EXPECT_EQ(fuzz->what, "STEP entity #1 is defined twice, on lines 10 and 23 (12 names are defined more than once)");
}

// what OpenCASCADE's lexer does not take for a definition is not one here either
TEST(FileChecks, OnlyWhatTheLexerReadsAsADefinitionCounts) {
  TempDir dir("step");
  EXPECT_FALSE(step_with(dir, "#1 = A('#1 = B();');\n"));                 // in a string
  EXPECT_FALSE(step_with(dir, "#1 = A('it''s #1 = x', 'a'b #1 = c');\n"));  // a quote not before , or ) ends no string
  EXPECT_FALSE(step_with(dir, "#1 = A();\n/* #1 = B(); */\n/*/ #1 = */\n"));  // in comments
  EXPECT_FALSE(step_with(dir, "#1 = A();\n#1\n= B();\n"));                 // a line end before '=': a reference
  EXPECT_FALSE(step_with(dir, "#1 = A(#1, #1);\n"));                       // references
  EXPECT_FALSE(step_with(dir, "#1 = A();\nENDSEC;\nEND-ISO-10303-21;\n#1 = B();\n"));  // after the end
  EXPECT_TRUE(step_with(dir, "#1 = A('s', 't');\n#1 = B();\n"));
  EXPECT_TRUE(step_with(dir, "#1 = A('&');\n#1 = B(&);\n"));  // ('&' alone is no scope)
  const std::optional<FileProblem> scoped = step_with(dir, "#1 = &scope #2 = A(); ENDSCOPE B();\n#2 = C();\n");
  ASSERT_TRUE(scoped);
  EXPECT_EQ(scoped->hint, "the file uses &SCOPE, whose local names OpenCASCADE's reader mishandles: export it without scopes");
}

}  // namespace
}  // namespace wearplace

#include "io/csv.hpp"

#include <gtest/gtest.h>

namespace wearplace::io {
namespace {

std::string message_of(const std::string& text) {
  try {
    parse_numeric_csv(text, "states.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError for:\n" << text;
  return {};
}

TEST(Csv, ReadsHeaderRowsCommentsAndCrlf) {
  const CsvTable t = parse_numeric_csv("# joint states\r\nq1, q2\r\n1, -2.5e-1\r\n\r\n3,4\r\n", "s.csv");
  EXPECT_EQ(t.header, (std::vector<std::string>{"q1", "q2"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(t.rows[0][1], -0.25);
  EXPECT_EQ(t.lines, (std::vector<int>{3, 5}));
  EXPECT_EQ(t.column("q2"), 1);
  EXPECT_EQ(t.column("q3"), -1);
}

TEST(Csv, WrongCellCountNamesTheLine) {
  EXPECT_NE(message_of("a,b,c\n1,2,3\n1,2\n").find("states.csv:3: row has 2 cells, the header has 3 columns"),
            std::string::npos);
}

TEST(Csv, TextOrNanNamesRowAndColumn) {
  EXPECT_NE(message_of("a,b\n1,2\n3,abc\n").find("states.csv:3:3: 'b': 'abc' is not a number"), std::string::npos);
  EXPECT_NE(message_of("a,b\n1,nan\n").find("states.csv:2:3: 'b': 'nan' is not a number"), std::string::npos);
  EXPECT_NE(message_of("a,b\ninf,1\n").find("'a': 'inf' is not a number"), std::string::npos);
  EXPECT_NE(message_of("a,b\n1,\n").find("states.csv:2:3: 'b': empty cell"), std::string::npos);
  EXPECT_NE(message_of("a,b\n1e999,1\n").find("is out of range"), std::string::npos);
}

TEST(Csv, HeaderProblems) {
  EXPECT_NE(message_of("").find("no header row"), std::string::npos);
  EXPECT_NE(message_of("a,a\n1,2\n").find("column name given twice"), std::string::npos);
  EXPECT_NE(message_of("a,,b\n1,2,3\n").find("header column 2 has no name"), std::string::npos);
  const CsvTable t = parse_numeric_csv("q1,qd1\n1,2\n", "s.csv");
  try {
    t.require_column("qdd1");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing column 'qdd1'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("columns found: 'q1', 'qd1'"), std::string::npos) << e.what();
  }
}

TEST(Csv, MissingFile) {
  try {
    read_numeric_csv("/nonexistent/x.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.csv: cannot open the file"), std::string::npos);
  }
}

}  // namespace
}  // namespace wearplace::io

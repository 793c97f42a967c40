// The JSON reader (nlohmann inside io), the text CSV reader with quoting, and binary STL round trips.

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/csv.hpp"
#include "io/json_reader.hpp"
#include "io/stl.hpp"

namespace wearplace::io {
namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(JsonReader, ReadsTypesInOrderAndKnowsWhereEachNodeIs) {
  const Json j = parse_json(R"({"b": 1, "a": [1.5, null, 3], "s": "x", "t": true, "o": {"k": -2}})", "r.json");
  ASSERT_EQ(j.members().size(), 5u);
  EXPECT_EQ(j.members()[0].first, "b");  // the file's order, not sorted
  EXPECT_EQ(j["b"].integer(), 1);
  EXPECT_EQ(j["a"].size(), 3u);
  EXPECT_TRUE(std::isnan(j["a"].numbers()[1]));
  EXPECT_EQ(j["a"][std::size_t{1}].number_or(7.0), 7.0);
  EXPECT_EQ(j["s"].str(), "x");
  EXPECT_TRUE(j["t"].boolean());
  EXPECT_EQ(j["o"]["k"].where(), "r.json: o.k");
  EXPECT_EQ(j["a"][std::size_t{2}].where(), "r.json: a[2]");
}

TEST(JsonReader, MissingKeysAndWrongTypesNameFileKeyAndWhatWasFound) {
  const Json j = parse_json(R"({"trajectories": [{"name": "A1", "valid": "many"}]})", "results.json");
  const std::string missing = message_of([&] { j["trajectories"][std::size_t{0}]["vaild_ff"]; });
  EXPECT_NE(missing.find("results.json: trajectories[0]: missing key 'vaild_ff'"), std::string::npos) << missing;
  const std::string type = message_of([&] { j["trajectories"][std::size_t{0}]["valid"].number(); });
  EXPECT_NE(type.find("results.json: trajectories[0].valid: expected a number, found a string"), std::string::npos) << type;
}

TEST(JsonReader, SyntaxErrorsGiveLineAndColumn) {
  const std::string m = message_of([] { parse_json("{\n  \"a\": 1,\n  \"b\": }\n", "broken.json"); });
  EXPECT_NE(m.find("broken.json:3:"), std::string::npos) << m;
  EXPECT_NE(message_of([] { read_json_file("/nonexistent/results.json"); }).find("cannot read '/nonexistent/results.json'"), std::string::npos);
}

// a number beyond a double's range is bad input, not a bug (a fuzz_part finding in a part.json)
TEST(JsonReader, ANumberOutOfRangeIsBadInput) {
  try {
    parse_json("{\"chunks\": 6666666666666666666666666666666666666666666666666666666602086778e517}", "part.json");
    FAIL() << "parsed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("part.json: not readable JSON"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("number overflow"), std::string::npos) << e.what();
  }
}

// an integer beyond a long's range is bad input, and never cast (undefined; a fuzz_part finding)
TEST(JsonReader, AnIntegerBeyondALongIsBadInput) {
  const Json j = parse_json("{\"shard\": 8.88889e+113, \"chunks\": -1e19, \"ok\": 9000000000000000000}", "part.json");
  EXPECT_NE(message_of([&] { j["shard"].integer(); }).find("part.json: shard: expected an integer of at most 18 digits, found 8.88889e+113"),
            std::string::npos);
  EXPECT_THROW(j["chunks"].integer(), InputError);
  EXPECT_EQ(j["ok"].integer(), 9000000000000000000L);
}

TEST(TextCsv, QuotedCellsRoundTripThroughCsvField) {
  const std::vector<std::string> cells = {"plain", "a,b", "say \"hi\"", "two\nlines", ""};
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + csv_field(cells[i]);
  const TextCsvTable t = parse_text_csv("c1,c2,c3,c4,c5\r\n" + line + "\n\n", "t.csv");
  ASSERT_EQ(t.row_count(), 1u);
  EXPECT_EQ(t.row(0).strings(), cells);
  EXPECT_EQ(t.lines[0], 2);
  EXPECT_EQ(t.require_column("c3"), 2u);
  EXPECT_EQ(csv_field("plain"), "plain");
}

TEST(TextCsv, RowsAfterBlankLinesAndQuotedCellsReadTheirOwnCells) {
  // the cells of every row are views into one buffer: each row's, after blank lines and quoted cells
  const TextCsvTable t = parse_text_csv("h1,h2\n\na,\"b,c\"\n\n\"\",d\nlast,\"say \"\"hi\"\"\"", "t.csv");
  ASSERT_EQ(t.row_count(), 3u);
  EXPECT_EQ(t.header, (std::vector<std::string>{"h1", "h2"}));
  EXPECT_EQ(t.row(0).strings(), (std::vector<std::string>{"a", "b,c"}));
  EXPECT_EQ(t.row(1).strings(), (std::vector<std::string>{"", "d"}));
  EXPECT_EQ(t.row(2)[1], "say \"hi\"");
  EXPECT_EQ(t.lines, (std::vector<int>{3, 5, 6}));
}

TEST(TextCsv, ARowWithTheWrongCellCountNamesItsLine) {
  const std::string m = message_of([] { parse_text_csv("a,b,c\n1,2,3\n4,5\n", "candidates.csv"); });
  EXPECT_NE(m.find("candidates.csv:3"), std::string::npos) << m;
  EXPECT_NE(m.find("2 cells where the header has 3"), std::string::npos) << m;
  EXPECT_NE(message_of([] { parse_text_csv("a\n\"open\n", "q.csv"); }).find("not closed"), std::string::npos);
}

TEST(Stl, BinaryRoundTripAndDamagedFiles) {
  const std::vector<Vector3> corners = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 0.5}};
  const std::string bytes = binary_stl(corners, "test");
  EXPECT_EQ(bytes.size(), 84u + 2u * 50u);
  const auto path = std::filesystem::temp_directory_path() / "wearplace-test-roundtrip.stl";
  std::ofstream(path, std::ios::binary) << bytes;
  const std::vector<Vector3> back = read_binary_stl(path.string());
  ASSERT_EQ(back.size(), corners.size());
  for (std::size_t i = 0; i < corners.size(); ++i) EXPECT_LT((back[i] - corners[i]).norm(), 1e-7);
  std::ofstream(path, std::ios::binary) << bytes.substr(0, 120);
  EXPECT_NE(message_of([&] { read_binary_stl(path.string()); }).find("is not a binary STL file"), std::string::npos);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace wearplace::io

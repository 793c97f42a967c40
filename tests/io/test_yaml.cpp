#include "io/yaml.hpp"

#include <functional>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace wearplace::io {
namespace {

const auto message_of = testing::input_error_message;

const char* kStudy = R"(name: demo
robot:
  urdf: ur3
  tool:
    mass: 1.5
    tcp_rpy_deg: [0, 90, 180]
search:
  spcing: 0.03
  regoin: {min: [0, 0, 0], max: [1, 1, 1]}
  yaw_deg: 45
)";

TEST(Yaml, TypedGettersConvertDegreeKeysToRadians) {
  const YamlDocument doc = YamlDocument::parse(kStudy, "study.yaml");
  const YamlNode tool = doc.root().at("robot").at("tool");
  EXPECT_DOUBLE_EQ(tool.get_double("mass", 0.0), 1.5);
  const Vector3 rpy = tool.at("tcp_rpy_deg").as_vector3();
  EXPECT_DOUBLE_EQ(rpy[1], M_PI / 2);
  EXPECT_DOUBLE_EQ(rpy[2], M_PI);
  EXPECT_DOUBLE_EQ(doc.root().at("search").at("yaw_deg").as_double(), M_PI / 4);
  EXPECT_DOUBLE_EQ(tool.get_double("missing", 7.0), 7.0);
  EXPECT_EQ(doc.root().get_string("name", ""), "demo");
}

TEST(Yaml, EveryUnknownKeyIsReportedWithLineAndSuggestion) {
  const YamlDocument doc = YamlDocument::parse(kStudy, "study.yaml");
  const YamlNode search = doc.root().at("search");
  search.check_keys({"region", "spacing", "anchor", "yaw_deg"});
  ASSERT_EQ(doc.problems().size(), 2u);
  const std::string msg = message_of([&] { doc.finish(); });
  EXPECT_NE(msg.find("study.yaml:8:3: 'search.spcing': unknown key 'spcing' in 'search' (did you mean 'spacing'?"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("study.yaml:9:3: 'search.regoin': unknown key 'regoin'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'region'?"), std::string::npos) << msg;
}

TEST(Yaml, TypeErrorNamesLineKeyAndValueAndKeepsEarlierProblems) {
  const YamlDocument doc = YamlDocument::parse("robot:\n  tool:\n    mass: heavy\n  tipp: x\n", "s.yaml");
  doc.root().at("robot").check_keys({"tool", "tip"});
  const std::string msg = message_of([&] { doc.root().at("robot").at("tool").at("mass").as_double(); });
  EXPECT_NE(msg.find("s.yaml:3:11: 'robot.tool.mass': expected a number, got 'heavy'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key 'tipp'"), std::string::npos) << msg;
}

TEST(Yaml, MissingRequiredKeyNamesTheParentAndATypo) {
  const YamlDocument doc = YamlDocument::parse("robot:\n  urfd: ur3\n", "s.yaml");
  const std::string msg = message_of([&] { doc.root().at("robot").at("urdf"); });
  EXPECT_NE(msg.find("s.yaml:2:3: 'robot.urdf': required key 'urdf' is missing in 'robot'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("is 'urfd' a misspelling of it?"), std::string::npos) << msg;
}

TEST(Yaml, DuplicateKeysAreProblems) {
  const YamlDocument doc = YamlDocument::parse("a: 1\nb: 2\na: 3\n", "d.yaml");
  doc.root().check_keys({"a", "b"});
  const std::string msg = message_of([&] { doc.finish(); });
  EXPECT_NE(msg.find("d.yaml:3:1: 'a': key 'a' is given twice"), std::string::npos) << msg;
}

// (found by tests/fuzz: a list where a key should be threw yaml-cpp's own exception, exit 1)
TEST(Yaml, AListOrAMapAsAKeyIsAProblemWithItsPlace) {
  const YamlDocument doc = YamlDocument::parse("objects:\n  - {name: stand, [-0 0.0]}\n", "k.yaml");
  const YamlNode item = doc.root().at("objects").at(0);
  std::string msg = message_of([&] { item.check_keys({"name"}); });
  EXPECT_NE(msg.find("k.yaml:2:19: 'objects[0]': a key must be a name, got a sequence"), std::string::npos) << msg;
  msg = message_of([&] { item.keys(); });
  EXPECT_NE(msg.find("a key must be a name, got a sequence"), std::string::npos) << msg;
}

TEST(Yaml, SyntaxErrorsCarryLineAndColumn) {
  const std::string msg = message_of([] { YamlDocument::parse("a: [1, 2\nb: 3\n", "bad.yaml"); });
  EXPECT_NE(msg.find("bad.yaml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("YAML syntax error"), std::string::npos) << msg;
}

TEST(Yaml, NumbersAreStrict) {
  const YamlDocument doc = YamlDocument::parse("a: nan\nb: 0x10\nc: 1e-3\nd: [1, 2]\ne: .inf\nf: yes\n", "n.yaml");
  const YamlNode root = doc.root();
  EXPECT_NE(message_of([&] { root.at("a").as_double(); }).find("expected a finite number, got 'nan'"), std::string::npos);
  EXPECT_NE(message_of([&] { root.at("b").as_double(); }).find("got '0x10'"), std::string::npos);
  EXPECT_DOUBLE_EQ(root.at("c").as_double(), 1e-3);
  EXPECT_NE(message_of([&] { root.at("d").as_vector3(); }).find("expected a list of 3 numbers, got 2 items"),
            std::string::npos);
  // no input is infinite: YAML's .inf is refused where it enters, with the file, line and key
  EXPECT_NE(message_of([&] { root.at("e").as_double(); }).find("n.yaml:5:4: 'e': expected a finite number, got '.inf'"), std::string::npos);
  EXPECT_TRUE(root.at("f").as_bool());
  EXPECT_NE(message_of([&] { root.at("c").as_bool(); }).find("expected true or false"), std::string::npos);
}

TEST(Yaml, MissingFileIsAnInputError) {
  const std::string msg = message_of([] { YamlDocument::load_file("/nonexistent/study.yaml"); });
  EXPECT_NE(msg.find("/nonexistent/study.yaml: cannot open the file"), std::string::npos) << msg;
}

TEST(Yaml, LoadsFromAFile) {
  testing::TempDir dir("yaml");
  testing::write_text(dir.file("s.yaml"), "speeds: [0.1, 0.2]\n");
  const YamlDocument doc = YamlDocument::load_file(dir.file("s.yaml"));
  EXPECT_EQ(doc.root().at("speeds").as_doubles(), (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(doc.root().at("speeds").at(1).key_path(), "speeds[1]");
}

}  // namespace
}  // namespace wearplace::io

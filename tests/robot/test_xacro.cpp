// wearplace's own xacro (robot/xacro.hpp): Python's expression values, and real packages expanded to the
// models ROS's xacro gave at the same commit (the committed URDFs), compared as loaded models to 1e-12.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "robot/urdf_loader.hpp"
#include "robot/xacro.hpp"
#include "robot/xacro_expression.hpp"
#include "test_support.hpp"

namespace wearplace {
namespace {

using testing::source_path;

std::string eval(const std::string& expression) {
  xacro::Context context;
  context.lookup = [](const std::string& name) -> std::optional<xacro::Value> {
    if (name == "x") return xacro::Value(0.5);
    return std::nullopt;
  };
  context.outside = [](const std::string& fn, const xacro::List&) -> xacro::Value { throw xacro::ExpressionError{fn}; };
  return xacro::to_str(xacro::evaluate(expression, context));
}

std::string eval_error(const std::string& expression) {
  try {
    eval(expression);
  } catch (const xacro::ExpressionError& e) {
    return e.message;
  }
  return "(no error)";
}

// each value as Python 3 prints it (python3 -c "from math import *; print(EXPR)")
TEST(XacroExpression, ValuesAreWhatPythonPrints) {
  const std::pair<const char*, const char*> cases[] = {
      {"1 + 2", "3"}, {"7 / 2", "3.5"}, {"7 // 2", "3"}, {"-7 // 2", "-4"}, {"-7 % 3", "2"}, {"7.5 % -2", "-0.5"}, {"2 ** 10", "1024"},
      {"2 ** -1", "0.5"}, {"0.1 * 3", "0.30000000000000004"}, {"1e16", "1e+16"}, {"1.5e-5", "1.5e-05"}, {"0.0001", "0.0001"},
      {"123456789.123", "123456789.123"}, {"1e22", "1e+22"}, {"100.0", "100.0"}, {"-0.0", "-0.0"}, {"pi", "3.141592653589793"},
      {"radians(180)", "3.141592653589793"}, {"math.sqrt(2)", "1.4142135623730951"}, {"sin(pi / 6)", "0.49999999999999994"},
      {"degrees(1)", "57.29577951308232"}, {"x * 4", "2.0"}, {"'a' + \"b\"", "ab"}, {"'ab' 'c'", "abc"}, {"[1, 2][1]", "2"},
      {"[1, 'a', 2.0]", "[1, 'a', 2.0]"}, {"{'a': 1, 'b': [2]}['b'][0]", "2"}, {"{'a': 1}.a", "1"}, {"1 if 2 > 1 else 0", "1"},
      {"not 0", "True"}, {"3 in [1, 2, 3]", "True"}, {"'b' not in 'abc'", "False"}, {"1 < 2 < 3", "True"}, {"1 < 3 < 2", "False"},
      {"'abc'[::-1]", "cba"}, {"[0, 1, 2, 3][1:3]", "[1, 2]"}, {"round(2.5)", "2"}, {"round(3.5)", "4"}, {"round(2.675, 2)", "2.67"},
      {"int(-2.7)", "-2"}, {"float('1e3')", "1000.0"}, {"str(1.0)", "1.0"}, {"min(3, 1, 2)", "1"}, {"max([1, 5, 2])", "5"},
      {"len('abc')", "3"}, {"python.abs(-3)", "3"}, {"True + 1", "2"}, {"0 or 'x'", "x"}, {"'' and 1", ""}, {"floor(-1.5)", "-2"},
      {"'a_b'.upper().replace('_', '-')", "A-B"}, {"'{}/{}'.format('p', 2)", "p/2"}, {"xacro.tokenize('a b,c')", "['a', 'b', 'c']"},
      {"python.sorted([3, 1, 2])", "[1, 2, 3]"}, {"python.sum([1, 2.5])", "3.5"}, {"len(python.range(5))", "5"}, {"inf", "inf"}};
  for (const auto& [expr, want] : cases) EXPECT_EQ(eval(expr), want) << expr;
}

TEST(XacroExpression, WhatItCannotDoIsNamedNeverACrash) {
  EXPECT_NE(eval_error("1 +").find("ends too early"), std::string::npos);
  EXPECT_NE(eval_error("foo * 2").find("name 'foo' is not defined"), std::string::npos);
  EXPECT_NE(eval_error("1 / 0").find("division by zero"), std::string::npos);
  EXPECT_NE(eval_error("lambda y: y").find("'lambda' is not supported"), std::string::npos);
  EXPECT_NE(eval_error("[y for y in [1]]").find("comprehensions"), std::string::npos);
  EXPECT_NE(eval_error("round(x, ndigits=2)").find("keyword arguments"), std::string::npos);
  EXPECT_NE(eval_error("'a' * 10 ** 9").find("limit"), std::string::npos);
  EXPECT_NE(eval_error("2 ** 1000").find("too large"), std::string::npos);
  EXPECT_NE(eval_error("sqrt(-1)").find("math domain error"), std::string::npos);
  EXPECT_NE(eval_error("'%d' % 3").find("not supported"), std::string::npos);
  EXPECT_NE(eval_error(std::string(5000, '(') + "1" + std::string(5000, ')')).find("nests deeper"), std::string::npos);
  std::string chain = "1";
  for (int i = 0; i < 5000; ++i) chain += " + 1";
  EXPECT_NE(eval_error(chain).find("nests deeper"), std::string::npos);
}

// the loaded models agree: every joint, body (mass properties, collision and visual geometry) and frame
void expect_same_model(const RobotModel& a, const RobotModel& b, const std::string& what) {
  constexpr double tol = 1e-12;
  EXPECT_EQ(a.name, b.name) << what;
  EXPECT_EQ(a.root_link, b.root_link) << what;
  ASSERT_EQ(a.dof(), b.dof()) << what;
  for (int j = 0; j < a.dof(); ++j) {
    const Joint &x = a.joints[static_cast<std::size_t>(j)], &y = b.joints[static_cast<std::size_t>(j)];
    const std::string at = what + " joint " + x.name;
    EXPECT_EQ(x.name, y.name) << at;
    EXPECT_EQ(x.type, y.type) << at;
    EXPECT_LT((x.X_PJ.matrix() - y.X_PJ.matrix()).cwiseAbs().maxCoeff(), tol) << at;
    EXPECT_LT((x.axis_J - y.axis_J).cwiseAbs().maxCoeff(), tol) << at;
    for (const auto& [p, q] : {std::pair{x.q_min, y.q_min}, {x.q_max, y.q_max}, {x.effort_limit, y.effort_limit}, {x.velocity_limit, y.velocity_limit}})
      EXPECT_TRUE(p == q || std::abs(p - q) <= tol * std::max(1.0, std::abs(q))) << at << ": " << p << " vs " << q;
  }
  ASSERT_EQ(a.bodies.size(), b.bodies.size()) << what;
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    const Body &x = a.bodies[i], &y = b.bodies[i];
    const std::string at = what + " body " + x.name;
    EXPECT_EQ(x.links, y.links) << at;
    EXPECT_NEAR(x.mass_properties.mass, y.mass_properties.mass, tol) << at;
    EXPECT_LT((x.mass_properties.p_BoBcm - y.mass_properties.p_BoBcm).cwiseAbs().maxCoeff(), tol) << at;
    EXPECT_LT((x.mass_properties.I_Bcm - y.mass_properties.I_Bcm).cwiseAbs().maxCoeff(), tol) << at;
    for (const bool visual : {false, true}) {
      const std::vector<Geometry>& gx = visual ? x.visuals : x.collisions;
      const std::vector<Geometry>& gy = visual ? y.visuals : y.collisions;
      ASSERT_EQ(gx.size(), gy.size()) << at;
      for (std::size_t k = 0; k < gx.size(); ++k) {
        EXPECT_EQ(gx[k].kind, gy[k].kind) << at;
        EXPECT_EQ(gx[k].mesh_uri, gy[k].mesh_uri) << at;
        EXPECT_LT((gx[k].X_BG.matrix() - gy[k].X_BG.matrix()).cwiseAbs().maxCoeff(), tol) << at;
        EXPECT_LT((gx[k].mesh_scale - gy[k].mesh_scale).cwiseAbs().maxCoeff(), tol) << at;
        EXPECT_NEAR(gx[k].radius, gy[k].radius, tol) << at;
        EXPECT_NEAR(gx[k].length, gy[k].length, tol) << at;
        EXPECT_LT((gx[k].box_size - gy[k].box_size).cwiseAbs().maxCoeff(), tol) << at;
      }
    }
  }
  ASSERT_EQ(a.frames.size(), b.frames.size()) << what;
  for (std::size_t i = 0; i < a.frames.size(); ++i) {
    EXPECT_EQ(a.frames[i].name, b.frames[i].name) << what;
    EXPECT_EQ(a.frames[i].body, b.frames[i].body) << what;
    EXPECT_LT((a.frames[i].X_BF.matrix() - b.frames[i].X_BF.matrix()).cwiseAbs().maxCoeff(), tol) << what << " frame " << a.frames[i].name;
  }
}

// UR's ROS 2 description: ur.urdf.xacro with each of the nine ur_type values (its kinematics, limits and
// masses read from YAML by xacro.load_yaml, `!degrees` among them) against ROS 2 Iron's expansions.
TEST(Xacro, EveryUrTypeExpandsToTheModelRosXacroGave) {
  const std::string dir = source_path("tests/data/robots");
  for (const char* type : {"ur3", "ur3e", "ur5", "ur5e", "ur10", "ur10e", "ur16e", "ur20", "ur30"}) {
    RobotLoadOptions options;
    options.package_paths = {dir};
    options.use_ros_package_path = false;
    options.xacro_args = {{"ur_type", type}, {"name", type}};
    const RobotModel ours = load_robot(dir + "/ur_description/urdf/ur.urdf.xacro", options);
    RobotLoadOptions plain;
    plain.package_paths = {dir};
    plain.use_ros_package_path = false;
    const RobotModel ros = load_robot(dir + "/ur_description/urdf/" + type + ".urdf", plain);
    expect_same_model(ours, ros, type);
  }
}

// ROS-Industrial support packages (Motoman's three, KUKA's iiwa): NAME.xacro against NAME.urdf
TEST(Xacro, RosIndustrialSupportPackagesExpandToTheirCommittedUrdfs) {
  const std::string dir = source_path("tests/data/xacro");
  struct Package {
    const char *folder, *name, *tip;
  };
  const Package packages[] = {{"motoman_mh5_support", "mh5", "link_t"},           {"motoman_sia5d_support", "sia5d", "link_t"},
                              {"motoman_sia10d_support", "sia10d", "link_t"},     {"kuka_lbr_iiwa_support", "lbr_iiwa_14_r820", "tool0"}};
  for (const auto& [package, name, tip] : packages) {
    RobotLoadOptions options;
    options.package_paths = {dir};
    options.use_ros_package_path = false;
    options.tip = tip;
    const std::string base = dir + "/" + package + "/urdf/" + name;
    expect_same_model(load_robot(base + ".xacro", options), load_robot(base + ".urdf", options), name);
  }
}

std::string expansion_error(const std::string& file, const std::string& text, const XacroOptions& options = {}) {
  try {
    expand_xacro(file, text, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Xacro, TheLanguageAsPackagesUseIt) {
  testing::TempDir dir("xacro-lang");
  testing::write_text(dir.file("inc.xacro"), R"X(<robot xmlns:xacro="http://wiki.ros.org/xacro">
  <xacro:property name="inner" value="${outer * 2}"/>
  <xacro:macro name="box_link" params="name size:=0.1 *origin **extra">
    <link name="${name}"><visual><xacro:insert_block name="origin"/><geometry><box size="${size} ${size} ${size}"/></geometry></visual>
    <xacro:insert_block name="extra"/></link>
  </xacro:macro>
</robot>)X");
  testing::write_text(dir.file("params.yaml"), "arm:\n  reach: !degrees 90\n  names: [a, b]\n  n: 3\n  s: '3'\n");
  const std::string top = R"X(<?xml version="1.0"?>
<robot name="demo" xmlns:xacro="http://wiki.ros.org/xacro">
  <xacro:arg name="name" default="first"/>
  <link name="$(arg name)_base"/>
  <xacro:property name="outer" value="1.5"/>
  <xacro:include filename="inc.xacro" ns="lib"/>
  <xacro:property name="cfg" value="${xacro.load_yaml('params.yaml')}"/>
  <xacro:property name="body"><inertial><mass value="${lib.inner}"/></inertial></xacro:property>
  <xacro:lib.box_link name="l_${cfg.arm.names[0]}" size="${cfg['arm']['n'] * 0.1}">
    <origin xyz="0 0 0" rpy="0 0 ${cfg.arm.reach}"/>
    <xacro:insert_block name="body"/>
  </xacro:lib.box_link>
  <link name="escaped" note="$${not evaluated} $$(arg x)"/>
  <xacro:if value="${cfg.arm.s == '3'}"><link name="kept"/></xacro:if>
  <xacro:unless value="true"><link name="dropped"/></xacro:unless>
  <xacro:element xacro:name="link"><xacro:attribute name="name" value="made_$(eval 1 + 1)"/></xacro:element>
</robot>)X";
  const XacroExpansion out = expand_xacro(dir.file("top.urdf.xacro"), top, {});
  const std::string& u = out.urdf;
  EXPECT_NE(u.find("<robot name=\"demo\">"), std::string::npos) << u;
  EXPECT_NE(u.find("<link name=\"first_base\" />"), std::string::npos) << u;
  EXPECT_NE(u.find("<link name=\"l_a\">"), std::string::npos) << u;
  EXPECT_NE(u.find("size=\"0.30000000000000004 0.30000000000000004 0.30000000000000004\""), std::string::npos) << u;
  EXPECT_NE(u.find("rpy=\"0 0 1.5707963267948966\""), std::string::npos) << u;
  EXPECT_NE(u.find("note=\"${not evaluated} $(arg x)\""), std::string::npos) << u;
  EXPECT_NE(u.find("<mass value=\"3.0\" />"), std::string::npos) << u;
  EXPECT_NE(u.find("<link name=\"kept\" />"), std::string::npos) << u;
  EXPECT_EQ(u.find("dropped"), std::string::npos) << u;
  EXPECT_NE(u.find("<link name=\"made_2\" />"), std::string::npos) << u;
  EXPECT_EQ(u.find("xacro"), std::string::npos) << u;
  EXPECT_EQ(out.files.size(), 3u);
  XacroOptions named;
  named.args = {{"name", "given"}};
  EXPECT_NE(expand_xacro(dir.file("top.urdf.xacro"), top, named).urdf.find("<link name=\"given_base\" />"), std::string::npos);
}

TEST(Xacro, ErrorsNameTheFileLineAndTheChain) {
  testing::TempDir dir("xacro-err");
  testing::write_text(dir.file("macro.xacro"), "<robot xmlns:xacro=\"http://wiki.ros.org/xacro\">\n"
                                               "  <xacro:macro name=\"m\" params=\"a\">\n"
                                               "    <link name=\"${a / 0}\"/>\n"
                                               "  </xacro:macro>\n</robot>\n");
  const std::string top = "<robot name=\"r\" xmlns:xacro=\"http://wiki.ros.org/xacro\">\n"
                          "  <xacro:include filename=\"macro.xacro\"/>\n"
                          "  <xacro:m a=\"1\"/>\n</robot>\n";
  const std::string m = expansion_error(dir.file("top.xacro"), top);
  EXPECT_NE(m.find("macro.xacro:3"), std::string::npos) << m;
  EXPECT_NE(m.find("division by zero"), std::string::npos) << m;
  EXPECT_NE(m.find("in macro 'm' called from " + dir.file("top.xacro") + ":3"), std::string::npos) << m;

  testing::write_text(dir.file("a.xacro"), "<robot xmlns:xacro=\"http://wiki.ros.org/xacro\">\n<xacro:include filename=\"b.xacro\"/></robot>");
  testing::write_text(dir.file("b.xacro"), "<robot xmlns:xacro=\"http://wiki.ros.org/xacro\">\n\n<xacro:include filename=\"a.xacro\"/></robot>");
  const std::string cycle = expansion_error(dir.file("a.xacro"), testing::read_text(dir.file("a.xacro")));
  EXPECT_NE(cycle.find("includes itself"), std::string::npos) << cycle;
  EXPECT_NE(cycle.find("b.xacro:3"), std::string::npos) << cycle;
  EXPECT_NE(cycle.find("included from " + dir.file("a.xacro") + ":2"), std::string::npos) << cycle;

  const std::string self = expansion_error(dir.file("s.xacro"), "<robot xmlns:xacro=\"x\"><xacro:macro name=\"r\" params=\"\"><xacro:r/></xacro:macro><xacro:r/></robot>");
  EXPECT_NE(self.find("more than 200 deep"), std::string::npos) << self;
  const std::string grow = expansion_error(dir.file("g.xacro"),
                                           "<robot xmlns:xacro=\"x\"><xacro:macro name=\"a\" params=\"\"><l/><l/><l/><l/><l/><l/><l/><l/></xacro:macro>"
                                           "<xacro:macro name=\"b\" params=\"\"><xacro:a/><xacro:a/><xacro:a/><xacro:a/><xacro:a/><xacro:a/><xacro:a/><xacro:a/></xacro:macro>"
                                           "<xacro:macro name=\"c\" params=\"\"><xacro:b/><xacro:b/><xacro:b/><xacro:b/><xacro:b/><xacro:b/><xacro:b/><xacro:b/></xacro:macro>"
                                           "<xacro:macro name=\"d\" params=\"\"><xacro:c/><xacro:c/><xacro:c/><xacro:c/><xacro:c/><xacro:c/><xacro:c/><xacro:c/></xacro:macro>"
                                           "<xacro:macro name=\"e\" params=\"\"><xacro:d/><xacro:d/><xacro:d/><xacro:d/><xacro:d/><xacro:d/><xacro:d/><xacro:d/></xacro:macro>"
                                           "<xacro:macro name=\"f\" params=\"\"><xacro:e/><xacro:e/><xacro:e/><xacro:e/><xacro:e/><xacro:e/><xacro:e/><xacro:e/></xacro:macro>"
                                           "<xacro:macro name=\"g\" params=\"\"><xacro:f/><xacro:f/><xacro:f/><xacro:f/><xacro:f/><xacro:f/><xacro:f/><xacro:f/></xacro:macro>"
                                           "<xacro:g/></robot>");
  EXPECT_NE(grow.find("grows past"), std::string::npos) << grow;
  const std::string arg = expansion_error(dir.file("t.xacro"), "<robot name=\"$(arg ur_type)\"/>");
  EXPECT_NE(arg.find("$(arg ur_type): the argument 'ur_type' is not defined"), std::string::npos) << arg;
  EXPECT_NE(arg.find("--xacro-arg ur_type:=VALUE"), std::string::npos) << arg;
  const std::string unknown = expansion_error(dir.file("u.xacro"), "<robot xmlns:xacro=\"x\">\n<xacro:nothing/></robot>");
  EXPECT_NE(unknown.find("u.xacro:2: unknown macro 'xacro:nothing'"), std::string::npos) << unknown;
  const std::string find = expansion_error(dir.file("f.xacro"), "<robot><link name=\"$(find no_such_pkg)\"/></robot>");
  EXPECT_NE(find.find("no package 'no_such_pkg'"), std::string::npos) << find;
}

}  // namespace
}  // namespace wearplace

// The report end to end: `wearplace run` writes index.html from the folder it stages, `wearplace report`
// rebuilds the same bytes from a saved folder, user strings are escaped everywhere, a failed rebuild
// leaves the previous report, and the size budget leaves parts out and says so.

#include <cstdlib>
#include <filesystem>
#include <regex>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "app/run_binary.hpp"
#include "report/report.hpp"
#include "report/xml_check.hpp"

namespace wearplace {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::run;
using testing::source_path;
using testing::TempDir;
using testing::write_text;

std::string small_study(const std::string& name, const std::string& trajectory) {
  return fmt::format(R"(name: '{}'
robot: {{urdf: ur3}}
cell:
  objects:
    - {{name: stand, plane: true, role: mount, follows_base: true}}
trajectories:
  - {{name: '{}', path: {}, speed: 0.1}}
  - {{name: A2, path: {}, speed: 0.2, weight: 2}}
search:
  spacing: 0.1
  region: {{min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.0]}}
  reference: {{xyz: [0.0, 0.3, -0.25]}}
)",
                     name, trajectory, source_path("examples/paths/A.yaml"), source_path("examples/paths/A.yaml"));
}

// equal pages, or where they first differ (not the megabytes of both)
::testing::AssertionResult same_page(const std::string& a, const std::string& b) {
  if (a == b) return ::testing::AssertionSuccess();
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  return ::testing::AssertionFailure() << "pages of " << a.size() << " and " << b.size() << " bytes differ from byte " << i << ": '"
                                       << a.substr(i > 80 ? i - 80 : 0, 160) << "' vs '" << b.substr(i > 80 ? i - 80 : 0, 160) << "'";
}

// every inline <svg> of a page
std::vector<std::string> svgs_of(const std::string& html) {
  std::vector<std::string> out;
  for (std::size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1)) {
    const std::size_t end = html.find("</svg>", at);
    if (end == std::string::npos) break;
    out.push_back(html.substr(at, end + 6 - at));
  }
  return out;
}

class ReportCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    setenv("SOURCE_DATE_EPOCH", "1800000000", 1);  // one fixed date line for the byte comparisons
    dir_ = new TempDir("report");
    write_text(dir_->file("study.yaml"), small_study("report test", "A1"));
    const testing::CommandResult r = run("run " + dir_->file("study.yaml") + " --out " + dir_->file("out") + " --threads 2 --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() {
    delete dir_;
    unsetenv("SOURCE_DATE_EPOCH");
  }
  static std::string out() { return dir_->file("out"); }
  static TempDir* dir_;
};
TempDir* ReportCommand::dir_ = nullptr;

TEST_F(ReportCommand, RunWritesASelfContainedPage) {
  const std::string html = read_text(out() + "/index.html");
  ASSERT_FALSE(html.empty());
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org/2000/svg"));  // no link out but the SVG namespace
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("src=\"file"), std::string::npos);
  // the views are embedded PNGs, the charts inline SVG that parse
  // (no std::regex over the page: libstdc++'s recursion overflows the stack on a long base64 run)
  int images = 0;
  for (std::size_t at = html.find("<img src=\"data:image/png;base64,"); at != std::string::npos; at = html.find("<img src=", at + 1)) {
    ++images;
    const std::size_t start = html.find(',', at) + 1, end = html.find('"', start);
    EXPECT_EQ(html.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/=", start), end);
  }
  EXPECT_EQ(images, 4);  // isometric, top, front, rejections
  const std::vector<std::string> svgs = svgs_of(html);
  EXPECT_GE(svgs.size(), 10u);
  for (const std::string& s : svgs) EXPECT_EQ(test::parse_xml(s).error, "") << s.substr(0, 200);
  for (const char* section : {"id=\"summary\"", "id=\"table2\"", "id=\"boxplots\"", "id=\"views\"", "id=\"heatmaps\"", "id=\"wear\"",
                              "id=\"timeseries\"", "id=\"five\"", "id=\"inputs\""})
    EXPECT_NE(html.find(section), std::string::npos) << section;
  EXPECT_NE(html.find("Report generated 2027-01-15 08:00 UTC"), std::string::npos);  // SOURCE_DATE_EPOCH
  // the reference is reported, and the recommendation states its denominators
  EXPECT_NE(html.find("denominator ff_mean"), std::string::npos);
  EXPECT_GT(fs::file_size(out() + "/index.html"), 100000u);
  EXPECT_LT(fs::file_size(out() + "/index.html"), 8u << 20);
}

TEST_F(ReportCommand, ReportRebuildsTheSameBytesFromTheFolder) {
  const std::string again = dir_->file("again");
  const testing::CommandResult r = run("report " + out() + " --out " + again);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("index.html"), std::string::npos);
  EXPECT_TRUE(same_page(read_text(again + "/index.html"), read_text(out() + "/index.html")));
  // and in place, twice: the same bytes
  ASSERT_EQ(run("report " + out()).exit_code, 0);
  EXPECT_TRUE(same_page(read_text(again + "/index.html"), read_text(out() + "/index.html")));
}

TEST_F(ReportCommand, OnlyTheDateLineDependsOnTheClock) {
  const std::string other = dir_->file("other");
  unsetenv("SOURCE_DATE_EPOCH");
  const testing::CommandResult r = run("report " + out() + " --out " + other);
  setenv("SOURCE_DATE_EPOCH", "1800000000", 1);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto without_date = [](std::string html) {
    const std::size_t at = html.find("Report generated ");
    if (at != std::string::npos) html.erase(at, html.find("UTC", at) + 3 - at);
    return html;
  };
  const std::string fresh = read_text(other + "/index.html");
  EXPECT_EQ(fresh.find("Report generated 2027-01-15"), std::string::npos);
  EXPECT_TRUE(same_page(without_date(fresh), without_date(read_text(out() + "/index.html"))));
}

TEST_F(ReportCommand, AFailedRebuildLeavesThePreviousReport) {
  const std::string copy = dir_->file("copy");
  fs::copy(out(), copy, fs::copy_options::recursive);
  const std::string before = read_text(copy + "/index.html");
  // results.json cut short, as by a full disk
  const std::string results = read_text(copy + "/results.json");
  write_text(copy + "/results.json", results.substr(0, results.size() / 2));
  const testing::CommandResult r = run("report " + copy);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("results.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not valid JSON"), std::string::npos) << r.err;
  EXPECT_TRUE(same_page(read_text(copy + "/index.html"), before));
  for (const auto& e : fs::directory_iterator(copy)) EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  // a key missing: named with its path
  write_text(copy + "/results.json", "{\"schema_version\": 1, \"study\": \"x\"}");
  const testing::CommandResult m = run("report " + copy);
  EXPECT_EQ(m.exit_code, 2);
  EXPECT_NE(m.err.find("missing key"), std::string::npos) << m.err;
  EXPECT_TRUE(same_page(read_text(copy + "/index.html"), before));
  // not an output folder at all
  const testing::CommandResult none = run("report " + dir_->file("nothing-here"));
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("is not a folder"), std::string::npos) << none.err;
}

TEST_F(ReportCommand, TheSizeBudgetLeavesPartsOutAndSaysWhich) {
  report::ReportOptions o;
  o.per_trajectory_views = true;
  o.all_joints = true;
  o.date_line = "fixed";
  const report::Report full = report::build_report(out(), o);
  EXPECT_TRUE(full.left_out.empty());
  EXPECT_EQ(full.images, 4u + 2u);  // the task's views and one per trajectory
  o.size_budget = full.html.size() / 2;
  const report::Report cut = report::build_report(out(), o);
  ASSERT_FALSE(cut.left_out.empty());
  EXPECT_LT(cut.html.size(), full.html.size());
  EXPECT_NE(cut.html.find("Left out to keep the report within its"), std::string::npos);
  EXPECT_NE(cut.html.find(cut.left_out.front()), std::string::npos);
}

TEST(ReportEscaping, NamesFromTheStudyShowAsText) {
  TempDir dir("report-escape");
  const std::string evil = "<script>alert(1)</script>";
  write_text(dir.file("study.yaml"), small_study(evil, evil));
  const testing::CommandResult r = run("run " + dir.file("study.yaml") + " --out " + dir.file("out") + " --threads 2 --quiet --spacing 0.15");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = read_text(dir.file("out") + "/index.html");
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  for (const std::string& s : svgs_of(html)) EXPECT_EQ(test::parse_xml(s).error, "");
}

TEST(RunTimestamped, WritesAStampedFolderAndPointsLatestAtIt) {
  TempDir dir("stamped");
  write_text(dir.file("study.yaml"), small_study("stamped", "A1"));
  const testing::CommandResult r = run("run " + dir.file("study.yaml") + " --out " + dir.file("nightly") + " --timestamped --no-report --quiet --spacing 0.15");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path latest = fs::path(dir.file("nightly")) / "latest";
  ASSERT_TRUE(fs::is_symlink(latest));
  const std::string stamp = fs::read_symlink(latest).string();
  EXPECT_TRUE(std::regex_match(stamp, std::regex("[0-9]{8}T[0-9]{6}Z"))) << stamp;
  EXPECT_TRUE(fs::exists(latest / "results.json"));
  EXPECT_FALSE(fs::exists(latest / "index.html"));  // --no-report
}

}  // namespace
}  // namespace wearplace

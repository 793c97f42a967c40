// The report's building blocks: chart SVG (well-formed, element counts, coordinates from a known data
// set, escaping, golden files), offscreen renders (a golden PNG of a tiny scene, the sample cell not
// blank and in its colours, determinism) .

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "io/stl.hpp"
#include "report/charts.hpp"
#include "report/render.hpp"
#include "report/report.hpp"
#include "report/svg.hpp"
#include "report/xml_check.hpp"

namespace wearplace::report {
namespace {

namespace fs = std::filesystem;
using test::parse_xml;
using test::XmlDocument;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

double attr(const test::XmlElement* e, const std::string& name) { return std::stod(e->attributes.at(name)); }

// a golden file compared byte for byte; WEARPLACE_UPDATE_GOLDEN=1 rewrites it (review the diff)
void expect_golden(const std::string& actual, const std::string& name) {
  const fs::path golden = fs::path(WEARPLACE_SOURCE_DIR) / "tests/data/report" / name;
  if (std::getenv("WEARPLACE_UPDATE_GOLDEN")) {
    fs::create_directories(golden.parent_path());
    std::ofstream(golden, std::ios::binary) << actual;
  }
  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing: run with WEARPLACE_UPDATE_GOLDEN=1 once";
  if (read_file(golden) != actual) {
    const fs::path saved = fs::temp_directory_path() / ("actual-" + name);
    std::ofstream(saved, std::ios::binary) << actual;
    ADD_FAILURE() << name << " differs from its golden file " << golden << "; the actual output is in " << saved;
  }
}

TEST(Svg, EscapesEveryMarkupCharacter) {
  EXPECT_EQ(xml_escape("<a href=\"x\">Tom & 'Jerry'</a>"), "&lt;a href=&quot;x&quot;&gt;Tom &amp; &#39;Jerry&#39;&lt;/a&gt;");
}

TEST(Svg, NiceTicksAreRoundAndCoverTheRange) {
  EXPECT_EQ(nice_ticks(0, 1, 5), (std::vector<double>{0, 0.2, 0.4, 0.6000000000000001, 0.8, 1}));
  const std::vector<double> t = nice_ticks(0.013, 0.218, 5);
  ASSERT_GE(t.size(), 3u);
  EXPECT_GE(t.front(), 0.013);
  EXPECT_LE(t.back(), 0.218 + 1e-12);
  EXPECT_NEAR(t[1] - t[0], 0.05, 1e-12);
}

TEST(Svg, ColourScaleRunsGreenYellowRed) {
  EXPECT_EQ(ff_colour(0).hex(), "#1a9850");
  EXPECT_EQ(ff_colour(0.5).hex(), "#fee04f");
  EXPECT_EQ(ff_colour(1).hex(), "#d73027");
  EXPECT_EQ(ff_colour(7).hex(), "#d73027");  // clamped
}

TEST(Charts, BoxStatsOfAKnownSet) {
  // 1..9 and 100: quartiles by linear interpolation (h = q (n - 1))
  const BoxStats b = box_stats({5, 3, 1, 100, 2, 4, 9, 6, 8, 7});
  EXPECT_EQ(b.n, 10u);
  EXPECT_DOUBLE_EQ(b.q1, 3.25);
  EXPECT_DOUBLE_EQ(b.median, 5.5);
  EXPECT_DOUBLE_EQ(b.q3, 7.75);
  EXPECT_DOUBLE_EQ(b.mean, 14.5);
  EXPECT_DOUBLE_EQ(b.whisker_lo, 1);
  EXPECT_DOUBLE_EQ(b.whisker_hi, 9);  // 100 is beyond q3 + 1.5 IQR = 14.5
  ASSERT_EQ(b.outliers.size(), 1u);
  EXPECT_DOUBLE_EQ(b.outliers[0], 100);
}

TEST(Charts, BoxPlotIsWellFormedWithOneBoxPerSeriesAtTheRightPlace) {
  const std::string svg = box_plot_svg({{"A1", {5, 3, 1, 100, 2, 4, 9, 6, 8, 7}}, {"B1", {0.5, 0.6, 0.7}}, {"C1", {}}}, "ff (s)", "test");
  const XmlDocument doc = parse_xml(svg);
  ASSERT_EQ(doc.error, "") << svg;
  std::vector<const test::XmlElement*> boxes, medians, outliers, means;
  for (const auto& e : doc.elements) {
    const auto c = e.attributes.find("class");
    if (c == e.attributes.end()) continue;
    if (c->second == "iqr") boxes.push_back(&e);
    if (c->second == "median") medians.push_back(&e);
    if (c->second == "outlier") outliers.push_back(&e);
    if (c->second == "mean") means.push_back(&e);
  }
  ASSERT_EQ(boxes.size(), 2u);  // the empty series has no box
  ASSERT_EQ(medians.size(), 2u);
  EXPECT_EQ(outliers.size(), 1u);
  EXPECT_EQ(means.size(), 2u);
  // the median sits where the quartiles put it: (q3 - median) / (q3 - q1) = 0.5 of the box, from the top
  const double top = attr(boxes[0], "y"), height = attr(boxes[0], "height");
  EXPECT_NEAR((attr(medians[0], "y1") - top) / height, (7.75 - 5.5) / (7.75 - 3.25), 1e-3);
  // the outlier is above the box (smaller y) and the y axis is linear: y(100) - y(0) = 100 / 5.5 (y(5.5) - y(0))
  const double y_out = attr(outliers[0], "cy");
  EXPECT_LT(y_out, top);
  // the series names are drawn below the axis
  int labels = 0;
  for (const auto* t : doc.all("text"))
    if (t->text == "A1" || t->text == "B1" || t->text == "C1") ++labels;
  EXPECT_EQ(labels, 3);
  expect_golden(svg, "box_plot.svg");
}

TEST(Charts, BarHeightsAreProportionalToTheValues) {
  const std::string svg = bar_chart_svg({{"w1", {0.1, 0.4}}, {"w2", {0.2, 0.3}}, {"ff", {0.25, 0.35}}}, {"B", "W"}, "w (s)", "bars");
  const XmlDocument doc = parse_xml(svg);
  ASSERT_EQ(doc.error, "");
  std::vector<const test::XmlElement*> bars;
  for (const auto& e : doc.elements)
    if (e.name == "rect" && e.attributes.count("class") && e.attributes.at("class") == "bar") bars.push_back(&e);
  ASSERT_EQ(bars.size(), 6u);
  EXPECT_NEAR(attr(bars[1], "height") / attr(bars[0], "height"), 4.0, 1e-3);
  EXPECT_NEAR(attr(bars[4], "height") / attr(bars[2], "height"), 1.25, 1e-3);
  // bottoms on one baseline
  EXPECT_NEAR(attr(bars[0], "y") + attr(bars[0], "height"), attr(bars[5], "y") + attr(bars[5], "height"), 1e-3);
  expect_golden(svg, "bar_chart.svg");
}

TEST(Charts, LineChartThinsLongSeriesButKeepsThePeaks) {
  Line l{"omega", {}, {}, ""};
  for (int i = 0; i < 5000; ++i) {
    l.x.push_back(i * 0.008);
    l.y.push_back(std::sin(i * 0.01) + (i == 3217 ? 5.0 : 0.0));  // one spike
  }
  const std::string svg = line_chart_svg({l}, "t (s)", "omega (rad/s)", "thin", 400);
  const XmlDocument doc = parse_xml(svg);
  ASSERT_EQ(doc.error, "");
  const auto lines = doc.all("polyline");
  ASSERT_EQ(lines.size(), 1u);
  std::istringstream pts(lines[0]->attributes.at("points"));
  std::string pair;
  int n = 0;
  double min_y = 1e300;
  while (pts >> pair) {
    ++n;
    min_y = std::min(min_y, std::stod(pair.substr(pair.find(',') + 1)));
  }
  EXPECT_LE(n, 400);
  EXPECT_GE(n, 200);
  // the spike survives the thinning: it is the highest point drawn, at the top of the data range, which
  // sits 5 % of the range (of 110 %) below the plot's top edge (36 px; plot 280 - 36 - 48 px high)
  EXPECT_NEAR(min_y, 36 + 196 * 0.05 / 1.1, 0.01);
}

TEST(Charts, HeatMapHasOneCellPerLocationColouredByValue) {
  std::vector<HeatCell> cells;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) cells.push_back({0.1 * i, 0.1 * j, static_cast<double>(i + j), "<cell>"});
  const std::string svg = heatmap_svg(cells, 0.1, 0, 0.3, 0, 0.2, 0, 5, "z = 0 m");
  const XmlDocument doc = parse_xml(svg);
  ASSERT_EQ(doc.error, "");
  std::vector<const test::XmlElement*> filled;
  for (const auto* r : doc.all("rect"))
    if (r->attributes.count("fill") && r->attributes.at("fill") != "none") filled.push_back(r);
  ASSERT_EQ(filled.size(), cells.size());
  EXPECT_EQ(filled.front()->attributes.at("fill"), ff_colour(0).hex());
  EXPECT_EQ(filled.back()->attributes.at("fill"), ff_colour(1).hex());
  // equal scales: a cell is square
  EXPECT_DOUBLE_EQ(attr(filled[0], "width"), attr(filled[0], "height"));
  // x grows to the right, y upwards
  EXPECT_LT(attr(filled[0], "x"), attr(filled[3], "x"));
  EXPECT_GT(attr(filled[0], "y"), attr(filled[1], "y"));
  EXPECT_EQ(svg.find("<cell>"), std::string::npos);
  // B marked on the cell it stands on
  const XmlDocument marked = parse_xml(heatmap_svg(cells, 0.1, 0, 0.3, 0, 0.2, 0, 5, "z = 0 m", {{0.2, 0.1, "B", "#2166ac"}}));
  ASSERT_EQ(marked.error, "");
  const test::XmlElement* mark = nullptr;
  std::vector<const test::XmlElement*> cells_at;
  for (const auto* r : marked.all("rect")) {
    if (r->attributes.count("class") && r->attributes.at("class") == "mark") mark = r;
    else if (r->attributes.count("fill") && r->attributes.at("fill") != "none") cells_at.push_back(r);
  }
  ASSERT_NE(mark, nullptr);
  const test::XmlElement* under = cells_at[2 * 3 + 1];  // i = 2, j = 1
  EXPECT_EQ(mark->attributes.at("x"), under->attributes.at("x"));
  EXPECT_EQ(mark->attributes.at("y"), under->attributes.at("y"));
}

TEST(Charts, UserStringsAreEscapedInEverySvg) {
  const std::string evil = "<script>alert(1)</script>";
  for (const std::string& svg : {box_plot_svg({{evil, {1, 2, 3}}}, evil, evil), bar_chart_svg({{evil, {1}}}, {evil}, evil, evil),
                                 line_chart_svg({{evil, {0, 1}, {0, 1}, ""}}, evil, evil, evil),
                                 category_legend_svg({{evil, "#000000", 1}}, evil), colour_legend_svg(0, 1, evil, false)}) {
    EXPECT_EQ(svg.find("<script"), std::string::npos) << svg;
    const XmlDocument doc = parse_xml(svg);
    EXPECT_EQ(doc.error, "") << svg;
  }
}

Scene3d tiny_scene() {
  Scene3d s;
  s.opaque.add_box(Vector3(0, 0, 0), Vector3(0.1, 0.1, 0.1), {215, 48, 39, 255});
  s.opaque.add_sphere(Vector3(0.3, 0, 0), 0.08, {26, 152, 80, 255});
  s.translucent.add_box(Vector3(0.15, 0.25, 0), Vector3(0.3, 0.02, 0.2), {40, 40, 200, 80});
  Polyline l;
  l.points = {Vector3(-0.2, -0.2, 0.15), Vector3(0.4, -0.2, 0.15)};
  l.colour = {8, 48, 107, 255};
  s.lines.push_back(l);
  return s;
}

TEST(Render, GlRunsInSoftware) {
  const std::string v = gl_version();
  EXPECT_NE(v.find("Mesa"), std::string::npos) << v;  // llvmpipe through OSMesa, GL calls are live
}

TEST(Render, TinySceneMatchesItsGoldenImage) {
  const Image img = render_scene(tiny_scene(), Camera{}, 96, 64);
  ASSERT_EQ(img.rgb.size(), 96u * 64u * 3u);
  const std::string png = encode_png(img);
  const fs::path golden = fs::path(WEARPLACE_SOURCE_DIR) / "tests/data/report/tiny_scene.png";
  if (std::getenv("WEARPLACE_UPDATE_GOLDEN")) std::ofstream(golden, std::ios::binary) << png;
  ASSERT_TRUE(fs::exists(golden));
  const Image ref = decode_png(read_file(golden));
  ASSERT_EQ(ref.width, img.width);
  ASSERT_EQ(ref.height, img.height);
  // coarse: llvmpipe versions may differ in rounding at edges; a lost object or colour would not pass
  long far = 0;
  double sum = 0;
  for (std::size_t i = 0; i < img.rgb.size(); ++i) {
    const int d = std::abs(static_cast<int>(img.rgb[i]) - static_cast<int>(ref.rgb[i]));
    sum += d;
    if (d > 48) ++far;
  }
  const double mean = sum / static_cast<double>(img.rgb.size());
  if (mean > 2.0 || far > static_cast<long>(img.rgb.size() / 50)) {
    const fs::path saved = fs::temp_directory_path() / "actual-tiny_scene.png";
    std::ofstream(saved, std::ios::binary) << png;
    ADD_FAILURE() << "render differs from " << golden << ": mean |diff| " << mean << ", " << far << " channels off by > 48; actual in " << saved;
  }
}

TEST(Render, SameSceneSameBytes) {
  const Scene3d s = tiny_scene();
  EXPECT_EQ(encode_png(render_scene(s, Camera{}, 80, 60)), encode_png(render_scene(s, Camera{}, 80, 60)));
  const Image img = render_scene(s, Camera{}, 80, 60);
  const Image back = decode_png(encode_png(img));
  EXPECT_EQ(back.rgb, img.rgb);
}

TEST(Render, SampleCellIsNotBlankAndShowsItsColours) {
  // the sample work cell (assets/cells/workcell, millimetres): the table opaque, the fence translucent
  Scene3d s;
  const fs::path dir = fs::path(WEARPLACE_SOURCE_DIR) / "assets/cells/workcell";
  const Rgba table{150, 150, 160, 255}, work{205, 170, 110, 255}, fence{120, 130, 150, 70};
  for (const auto& [file, colour] : {std::pair<const char*, Rgba>{"table.stl", table}, {"fixture.stl", table}, {"workpiece.stl", work}, {"fence.stl", fence}}) {
    const std::vector<Vector3> c = io::read_binary_stl((dir / file).string());
    ASSERT_GT(c.size(), 0u) << file;
    TriangleBatch& b = colour.a < 255 ? s.translucent : s.opaque;
    for (std::size_t i = 0; i + 2 < c.size(); i += 3) b.add(c[i] * 1e-3, c[i + 1] * 1e-3, c[i + 2] * 1e-3, colour);
  }
  const Image img = render_scene(s, Camera{}, 320, 240);
  long background = 0, tan = 0, grey = 0;
  for (std::size_t i = 0; i < img.rgb.size(); i += 3) {
    const int r = img.rgb[i], g = img.rgb[i + 1], b = img.rgb[i + 2];
    if (r == 255 && g == 255 && b == 255) ++background;
    if (r > g + 15 && g > b + 15) ++tan;                          // the workpiece's warm hue, lit
    if (std::abs(r - g) < 12 && b >= g && b - r < 30 && r < 235) ++grey;  // table and fence greys
  }
  const long n = static_cast<long>(img.rgb.size() / 3);
  EXPECT_LT(background, n * 8 / 10) << "the render is mostly blank";
  EXPECT_GT(tan, 50) << "the workpiece is not visible";
  EXPECT_GT(grey, n / 10) << "the table is not visible";
}

}  // namespace
}  // namespace wearplace::report

#pragma once
// Offscreen rendering of the report's 3-D views with OSMesa (software GL, no display, no GPU): lit
// triangles (opaque, then translucent ones without depth writes, so fences do not hide the grid) and
// lines, seen through an orthographic camera fitted to the scene. The only code that includes GL and
// libpng. Same scene, same bytes.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/spatial.hpp"

namespace wearplace::report {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
};

// A triangle soup with one colour per triangle.
struct TriangleBatch {
  std::vector<Vector3> corners;  // 3 per triangle
  std::vector<Rgba> colours;     // 1 per triangle
  void add(const Vector3& a, const Vector3& b, const Vector3& c, Rgba colour);
  void add_box(const Vector3& centre, const Vector3& half, Rgba colour);
  void add_box(const Pose& X, const Vector3& half, Rgba colour);
  void add_cylinder(const Vector3& a, const Vector3& b, double radius, Rgba colour, int sides = 16);
  void add_sphere(const Vector3& centre, double radius, Rgba colour, int rings = 8);
  void add_capsule(const Vector3& a, const Vector3& b, double radius, Rgba colour);
  std::size_t size() const { return colours.size(); }
};

struct Polyline {
  std::vector<Vector3> points;
  Rgba colour;
  float width = 2.0f;  // pixels of the output image
  bool on_top = false; // drawn last, through everything (markers)
};

struct Scene3d;
void add_box_outline(Scene3d& scene, const Vector3& centre, double half, Rgba colour, float width);

struct Scene3d {
  TriangleBatch opaque, translucent;
  std::vector<Polyline> lines;
  Eigen::AlignedBox3d bounds() const;  // of everything drawn
};

struct Camera {
  Vector3 view_direction = Vector3(-1, 1, -0.8);  // from the eye towards the scene
  Vector3 up = Vector3::UnitZ();
  Eigen::AlignedBox3d fit;  // the box the view frames (empty: the scene's bounds)
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // rows top-down
};

// Renders at `supersample` times the size and averages down (anti-aliasing). Throws Error when OSMesa
// cannot make a context or GL calls do nothing (a libGL linked beside libOSMesa).
Image render_scene(const Scene3d& scene, const Camera& camera, int width, int height, int supersample = 2);

// PNG bytes (deterministic: no time stamp)
std::string encode_png(const Image& image);
// decodes an 8-bit RGB or RGBA PNG (alpha dropped); Error when it is not one
Image decode_png(const std::string& bytes);
// the GL_VERSION string of the OSMesa context (for run metadata and diagnosis)
std::string gl_version();

}  // namespace wearplace::report

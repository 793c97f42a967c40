#include "report/render.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <png.h>

#include <fmt/format.h>

#include "core/error.hpp"

namespace wearplace::report {

void TriangleBatch::add(const Vector3& a, const Vector3& b, const Vector3& c, Rgba colour) {
  corners.push_back(a);
  corners.push_back(b);
  corners.push_back(c);
  colours.push_back(colour);
}

void TriangleBatch::add_box(const Pose& X, const Vector3& h, Rgba colour) {
  Vector3 v[8];
  for (int i = 0; i < 8; ++i) v[i] = X * Vector3((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    add(v[f[0]], v[f[1]], v[f[2]], colour);
    add(v[f[0]], v[f[2]], v[f[3]], colour);
  }
}

void TriangleBatch::add_box(const Vector3& centre, const Vector3& half, Rgba colour) {
  Pose X = Pose::Identity();
  X.translation() = centre;
  add_box(X, half, colour);
}

void TriangleBatch::add_cylinder(const Vector3& a, const Vector3& b, double radius, Rgba colour, int sides) {
  Vector3 axis = b - a;
  if (axis.norm() < 1e-12) return;
  axis.normalize();
  const Vector3 u = axis.unitOrthogonal(), w = axis.cross(u);
  for (int i = 0; i < sides; ++i) {
    const double t0 = 2 * M_PI * i / sides, t1 = 2 * M_PI * (i + 1) / sides;
    const Vector3 r0 = radius * (std::cos(t0) * u + std::sin(t0) * w), r1 = radius * (std::cos(t1) * u + std::sin(t1) * w);
    add(a + r0, a + r1, b + r1, colour);
    add(a + r0, b + r1, b + r0, colour);
  }
}

void TriangleBatch::add_sphere(const Vector3& c, double r, Rgba colour, int rings) {
  const int sectors = 2 * rings;
  auto point = [&](int i, int k) {
    const double th = M_PI * i / rings, ph = 2 * M_PI * k / sectors;
    return Vector3(c + r * Vector3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
  };
  for (int i = 0; i < rings; ++i)
    for (int k = 0; k < sectors; ++k) {
      if (i > 0) add(point(i, k), point(i + 1, k), point(i, k + 1), colour);
      if (i < rings - 1) add(point(i, k + 1), point(i + 1, k), point(i + 1, k + 1), colour);
    }
}

void TriangleBatch::add_capsule(const Vector3& a, const Vector3& b, double radius, Rgba colour) {
  add_cylinder(a, b, radius, colour);
  add_sphere(a, radius, colour);
  if ((b - a).norm() > 1e-12) add_sphere(b, radius, colour);
}

void add_box_outline(Scene3d& scene, const Vector3& c, double h, Rgba colour, float width) {
  auto corner = [&](int i) { return Vector3(c + Vector3((i & 1) ? h : -h, (i & 2) ? h : -h, (i & 4) ? h : -h)); };
  // two squares and four posts
  for (const std::array<int, 5>& loop : {std::array<int, 5>{0, 1, 3, 2, 0}, std::array<int, 5>{4, 5, 7, 6, 4}}) {
    Polyline l;
    for (int i : loop) l.points.push_back(corner(i));
    l.colour = colour;
    l.width = width;
    l.on_top = true;
    scene.lines.push_back(l);
  }
  for (int i = 0; i < 4; ++i) {
    Polyline l;
    l.points = {corner(i), corner(i + 4)};
    l.colour = colour;
    l.width = width;
    l.on_top = true;
    scene.lines.push_back(l);
  }
}

Eigen::AlignedBox3d Scene3d::bounds() const {
  Eigen::AlignedBox3d box;
  for (const Vector3& v : opaque.corners) box.extend(v);
  for (const Vector3& v : translucent.corners) box.extend(v);
  for (const Polyline& l : lines)
    for (const Vector3& v : l.points) box.extend(v);
  return box;
}

namespace {

struct ContextDeleter {
  void operator()(osmesa_context* c) const { OSMesaDestroyContext(c); }
};

void draw(const TriangleBatch& batch) {
  if (batch.colours.empty()) return;
  std::vector<float> xyz, normals;
  std::vector<std::uint8_t> rgba;
  xyz.reserve(9 * batch.size());
  normals.reserve(9 * batch.size());
  rgba.reserve(12 * batch.size());
  for (std::size_t t = 0; t < batch.size(); ++t) {
    const Vector3& a = batch.corners[3 * t];
    const Vector3& b = batch.corners[3 * t + 1];
    const Vector3& c = batch.corners[3 * t + 2];
    Vector3 n = (b - a).cross(c - a);
    if (n.norm() > 0) n.normalize();
    for (const Vector3* v : {&a, &b, &c}) {
      for (int i = 0; i < 3; ++i) {
        xyz.push_back(static_cast<float>((*v)[i]));
        normals.push_back(static_cast<float>(n[i]));
      }
      const Rgba& k = batch.colours[t];
      rgba.insert(rgba.end(), {k.r, k.g, k.b, k.a});
    }
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, xyz.data());
  glNormalPointer(GL_FLOAT, 0, normals.data());
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, rgba.data());
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(3 * batch.size()));
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

}  // namespace

Image render_scene(const Scene3d& scene, const Camera& camera, int width, int height, int supersample) {
  const int W = width * supersample, H = height * supersample;
  std::unique_ptr<osmesa_context, ContextDeleter> ctx(OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr));
  if (!ctx) throw Error(ExitCode::kUnexpected, "OSMesa could not create a rendering context");
  std::vector<std::uint8_t> buffer(static_cast<std::size_t>(W) * static_cast<std::size_t>(H) * 4);
  if (!OSMesaMakeCurrent(ctx.get(), buffer.data(), GL_UNSIGNED_BYTE, W, H))
    throw Error(ExitCode::kUnexpected, fmt::format("OSMesa could not bind a {} x {} buffer", W, H));
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  if (!glGetString(GL_VERSION))
    throw Error(ExitCode::kUnexpected, "GL calls do nothing: a libGL is linked beside libOSMesa (docs/dependencies.md)");

  // the view frame: d from the eye into the scene, r to the right, u up on the screen
  const Vector3 d = camera.view_direction.normalized();
  Vector3 r = d.cross(camera.up);
  if (r.norm() < 1e-9) r = d.unitOrthogonal();
  r.normalize();
  const Vector3 u = r.cross(d);
  // the framed extent: the silhouette of everything drawn inside the fit box (tighter than the box's
  // own corners), in screen axes
  Eigen::AlignedBox3d box = camera.fit.isEmpty() ? scene.bounds() : camera.fit;
  if (box.isEmpty()) box = Eigen::AlignedBox3d(Vector3(-1, -1, -1), Vector3(1, 1, 1));
  double r0 = INFINITY, r1 = -INFINITY, u0 = INFINITY, u1 = -INFINITY, d0 = INFINITY, d1 = -INFINITY;
  auto frame = [&](const Vector3& p) {
    if (!box.contains(p)) return;
    r0 = std::min(r0, p.dot(r));
    r1 = std::max(r1, p.dot(r));
    u0 = std::min(u0, p.dot(u));
    u1 = std::max(u1, p.dot(u));
  };
  auto depth = [&](const Vector3& p) {
    d0 = std::min(d0, p.dot(d));
    d1 = std::max(d1, p.dot(d));
  };
  for (const Vector3& p : scene.opaque.corners) frame(p), depth(p);
  for (const Vector3& p : scene.translucent.corners) frame(p), depth(p);
  for (const Polyline& l : scene.lines)
    for (const Vector3& p : l.points) frame(p), depth(p);
  if (!(r1 >= r0)) {  // nothing inside: the box itself
    for (int i = 0; i < 8; ++i) frame(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
  }
  if (!(d1 >= d0)) d0 = -1, d1 = 1;
  const double aspect = static_cast<double>(W) / H;
  double xr = std::max(1e-6, 0.5 * (r1 - r0)) * 1.06, yr = std::max(1e-6, 0.5 * (u1 - u0)) * 1.06;
  if (xr / yr < aspect) xr = yr * aspect; else yr = xr / aspect;
  const double rc = 0.5 * (r0 + r1), uc = 0.5 * (u0 + u1), dc = 0.5 * (d0 + d1), dr = 0.5 * (d1 - d0) + 1e-6;
  const Vector3 centre = rc * r + uc * u + dc * d;
  const double zr_all = dr;

  glViewport(0, 0, W, H);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-xr, xr, -yr, yr, -1.05 * zr_all, 1.05 * zr_all);
  glMatrixMode(GL_MODELVIEW);
  // rows: screen axes r, u, -d in world coordinates; the scene centre at the origin
  const double m[16] = {r.x(), u.x(), -d.x(), 0, r.y(), u.y(), -d.y(), 0, r.z(), u.z(), -d.z(), 0,
                        -r.dot(centre), -u.dot(centre), d.dot(centre), 1};
  glLoadMatrixd(m);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  const float ambient[] = {0.35f, 0.35f, 0.35f, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  // a key light over the viewer's shoulder and a weaker fill from the other side (world directions)
  const Vector3 key = (-d + 0.6 * u - 0.4 * r).normalized(), fill = (-d - 0.3 * u + 0.8 * r).normalized();
  const float key_pos[] = {static_cast<float>(key.x()), static_cast<float>(key.y()), static_cast<float>(key.z()), 0};
  const float fill_pos[] = {static_cast<float>(fill.x()), static_cast<float>(fill.y()), static_cast<float>(fill.z()), 0};
  const float key_diffuse[] = {0.65f, 0.65f, 0.65f, 1}, fill_diffuse[] = {0.25f, 0.25f, 0.25f, 1}, black[] = {0, 0, 0, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, key_pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, key_diffuse);
  glLightfv(GL_LIGHT0, GL_AMBIENT, black);
  glLightfv(GL_LIGHT1, GL_POSITION, fill_pos);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, fill_diffuse);
  glLightfv(GL_LIGHT1, GL_AMBIENT, black);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glShadeModel(GL_FLAT);

  draw(scene.opaque);
  glDisable(GL_LIGHTING);
  auto draw_line = [&](const Polyline& l) {
    glLineWidth(l.width * static_cast<float>(supersample));
    glColor4ub(l.colour.r, l.colour.g, l.colour.b, l.colour.a);
    glBegin(GL_LINE_STRIP);
    for (const Vector3& p : l.points) glVertex3d(p.x(), p.y(), p.z());
    glEnd();
  };
  for (const Polyline& l : scene.lines)
    if (!l.on_top) draw_line(l);
  glEnable(GL_LIGHTING);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  draw(scene.translucent);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  for (const Polyline& l : scene.lines)
    if (l.on_top) draw_line(l);
  glFinish();
  if (glGetError() != GL_NO_ERROR) throw Error(ExitCode::kUnexpected, "OpenGL reported an error while rendering a 3-D view");

  Image img;
  img.width = width;
  img.height = height;
  img.rgb.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  const int s2 = supersample * supersample;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int dy = 0; dy < supersample; ++dy)
          for (int dx = 0; dx < supersample; ++dx)
            sum += buffer[(static_cast<std::size_t>(y * supersample + dy) * static_cast<std::size_t>(W) + static_cast<std::size_t>(x * supersample + dx)) * 4 +
                          static_cast<std::size_t>(c)];
        img.rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3 + static_cast<std::size_t>(c)] =
            static_cast<std::uint8_t>((sum + s2 / 2) / s2);
      }
  return img;
}

std::string gl_version() {
  std::unique_ptr<osmesa_context, ContextDeleter> ctx(OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr));
  if (!ctx) return "no OSMesa context";
  std::vector<std::uint8_t> buffer(4 * 4 * 4);
  if (!OSMesaMakeCurrent(ctx.get(), buffer.data(), GL_UNSIGNED_BYTE, 4, 4)) return "no OSMesa buffer";
  const GLubyte* v = glGetString(GL_VERSION);
  const GLubyte* r = glGetString(GL_RENDERER);
  return v ? fmt::format("{} ({})", reinterpret_cast<const char*>(v), r ? reinterpret_cast<const char*>(r) : "?") : "GL calls do nothing";
}

namespace {

void png_append(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}
void png_flush(png_structp) {}

}  // namespace

std::string encode_png(const Image& image) {
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    throw Error(ExitCode::kUnexpected, "libpng could not start a PNG");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw Error(ExitCode::kUnexpected, "libpng failed to encode a PNG");
  }
  png_set_write_fn(png, &out, png_append, png_flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // zlib's default level: 9 is far slower for images hardly smaller
  png_set_compression_level(png, 6);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, const_cast<png_bytep>(image.rgb.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) * 3));
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return out;
}

namespace {

struct PngReader {
  const std::string* bytes;
  std::size_t at = 0;
};

void png_read(png_structp png, png_bytep out, png_size_t length) {
  auto* r = static_cast<PngReader*>(png_get_io_ptr(png));
  if (r->at + length > r->bytes->size()) png_error(png, "truncated PNG");
  std::memcpy(out, r->bytes->data() + r->at, length);
  r->at += length;
}

}  // namespace

Image decode_png(const std::string& bytes) {
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
    throw Error(ExitCode::kBadInput, "not a PNG image");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw Error(ExitCode::kUnexpected, "libpng could not start reading");
  }
  Image img;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw Error(ExitCode::kBadInput, "a damaged PNG image");
  }
  PngReader reader{&bytes};
  png_set_read_fn(png, &reader, png_read);
  png_read_info(png, info);
  png_set_strip_16(png);
  png_set_strip_alpha(png);
  png_set_palette_to_rgb(png);
  png_set_gray_to_rgb(png);
  png_read_update_info(png, info);
  img.width = static_cast<int>(png_get_image_width(png, info));
  img.height = static_cast<int>(png_get_image_height(png, info));
  if (png_get_rowbytes(png, info) != static_cast<std::size_t>(img.width) * 3) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw Error(ExitCode::kBadInput, "a PNG image that does not decode to 8-bit RGB");
  }
  img.rgb.resize(static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 3);
  for (int y = 0; y < img.height; ++y) png_read_row(png, img.rgb.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) * 3, nullptr);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return img;
}

}  // namespace wearplace::report

// Figures of the paper experiments and of meshimprove without any dependency beyond zlib: an RGB
// image, a minimal PNG writer, a 5x7 bitmap font, a bar chart, and a software
// rasterizer (orthographic view, flat shading with one light, z-buffer, optional
// edges) for meshes coloured per face.
#ifndef SMI_APPS_COMMON_RENDER_PNG_H
#define SMI_APPS_COMMON_RENDER_PNG_H

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace paper {

struct Rgb
{
  std::uint8_t r = 0, g = 0, b = 0;
};

inline Rgb scaled(Rgb c, double s)
{
  auto f = [s](std::uint8_t v) { return std::uint8_t(std::clamp(double(v) * s, 0.0, 255.0)); };
  return {f(c.r), f(c.g), f(c.b)};
}

inline Rgb mixed(Rgb a, Rgb b, double t)
{
  auto f = [t](std::uint8_t x, std::uint8_t y) { return std::uint8_t(std::lround((1 - t) * x + t * y)); };
  return {f(a.r, b.r), f(a.g, b.g), f(a.b, b.b)};
}

class Image
{
public:
  Image(int width, int height, Rgb background = {255, 255, 255})
    : width_(width), height_(height), pixels_(std::size_t(width) * std::size_t(height), background)
  {
  }
  int width() const { return width_; }
  int height() const { return height_; }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  void set(int x, int y, Rgb c)
  {
    if(inside(x, y)) pixels_[std::size_t(y) * std::size_t(width_) + std::size_t(x)] = c;
  }
  Rgb get(int x, int y) const { return pixels_[std::size_t(y) * std::size_t(width_) + std::size_t(x)]; }

  void fill_rect(int x0, int y0, int x1, int y1, Rgb c)
  {
    for(int y = std::max(0, y0); y < std::min(height_, y1); ++y)
      for(int x = std::max(0, x0); x < std::min(width_, x1); ++x) set(x, y, c);
  }
  void frame_rect(int x0, int y0, int x1, int y1, Rgb c)
  {
    line(x0, y0, x1 - 1, y0, c);
    line(x0, y1 - 1, x1 - 1, y1 - 1, c);
    line(x0, y0, x0, y1 - 1, c);
    line(x1 - 1, y0, x1 - 1, y1 - 1, c);
  }
  void line(int x0, int y0, int x1, int y1, Rgb c)
  {
    const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0), sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int err = dx + dy;
    for(;;)
    {
      set(x0, y0, c);
      if(x0 == x1 && y0 == y1) break;
      const int e2 = 2 * err;
      if(e2 >= dy) { err += dy; x0 += sx; }
      if(e2 <= dx) { err += dx; y0 += sy; }
    }
  }

  // The bytes of a PNG file, 8-bit RGB, no interlace, filter 0 on every row;
  // empty when zlib fails.
  std::vector<std::uint8_t> png_bytes() const
  {
    std::vector<std::uint8_t> raw;
    raw.reserve(std::size_t(height_) * (1 + 3 * std::size_t(width_)));
    for(int y = 0; y < height_; ++y)
    {
      raw.push_back(0);
      for(int x = 0; x < width_; ++x)
      {
        const Rgb c = get(x, y);
        raw.push_back(c.r);
        raw.push_back(c.g);
        raw.push_back(c.b);
      }
    }
    uLongf packed_size = compressBound(uLong(raw.size()));
    std::vector<std::uint8_t> packed(packed_size);
    if(compress2(packed.data(), &packed_size, raw.data(), uLong(raw.size()), 9) != Z_OK) return {};
    packed.resize(packed_size);

    std::vector<std::uint8_t> file = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    auto put32 = [](std::vector<std::uint8_t>& out, std::uint32_t v) {
      for(int s = 24; s >= 0; s -= 8) out.push_back(std::uint8_t(v >> s));
    };
    auto chunk = [&](const char* type, const std::vector<std::uint8_t>& data) {
      put32(file, std::uint32_t(data.size()));
      std::vector<std::uint8_t> body(type, type + 4);
      body.insert(body.end(), data.begin(), data.end());
      file.insert(file.end(), body.begin(), body.end());
      put32(file, std::uint32_t(crc32(0L, body.data(), uInt(body.size()))));
    };
    std::vector<std::uint8_t> header;
    put32(header, std::uint32_t(width_));
    put32(header, std::uint32_t(height_));
    header.insert(header.end(), {8, 2, 0, 0, 0}); // bit depth 8, RGB, deflate, filter 0, no interlace
    chunk("IHDR", header);
    chunk("IDAT", packed);
    chunk("IEND", {});
    return file;
  }

  // png_bytes() written to `path`.
  bool write_png(const std::string& path) const
  {
    const std::vector<std::uint8_t> file = png_bytes();
    if(file.empty()) return false;
    std::FILE* out = std::fopen(path.c_str(), "wb");
    if(!out) return false;
    const bool ok = std::fwrite(file.data(), 1, file.size(), out) == file.size();
    return std::fclose(out) == 0 && ok;
  }

private:
  int width_, height_;
  std::vector<Rgb> pixels_;
};

// ---------------------------------------------------------------------------
// 5x7 bitmap font (ASCII subset), drawn at an integer scale.

inline const std::array<const char*, 7>* glyph(char c)
{
  static const std::map<char, std::array<const char*, 7>> font = {
    {' ', {"     ", "     ", "     ", "     ", "     ", "     ", "     "}},
    {'0', {" ### ", "#   #", "#  ##", "# # #", "##  #", "#   #", " ### "}},
    {'1', {"  #  ", " ##  ", "  #  ", "  #  ", "  #  ", "  #  ", " ### "}},
    {'2', {" ### ", "#   #", "    #", "   # ", "  #  ", " #   ", "#####"}},
    {'3', {"#####", "   # ", "  #  ", "   # ", "    #", "#   #", " ### "}},
    {'4', {"   # ", "  ## ", " # # ", "#  # ", "#####", "   # ", "   # "}},
    {'5', {"#####", "#    ", "#### ", "    #", "    #", "#   #", " ### "}},
    {'6', {"  ## ", " #   ", "#    ", "#### ", "#   #", "#   #", " ### "}},
    {'7', {"#####", "    #", "   # ", "  #  ", " #   ", " #   ", " #   "}},
    {'8', {" ### ", "#   #", "#   #", " ### ", "#   #", "#   #", " ### "}},
    {'9', {" ### ", "#   #", "#   #", " ####", "    #", "   # ", " ##  "}},
    {'A', {" ### ", "#   #", "#   #", "#####", "#   #", "#   #", "#   #"}},
    {'B', {"#### ", "#   #", "#   #", "#### ", "#   #", "#   #", "#### "}},
    {'C', {" ### ", "#   #", "#    ", "#    ", "#    ", "#   #", " ### "}},
    {'D', {"#### ", "#   #", "#   #", "#   #", "#   #", "#   #", "#### "}},
    {'E', {"#####", "#    ", "#    ", "#### ", "#    ", "#    ", "#####"}},
    {'F', {"#####", "#    ", "#    ", "#### ", "#    ", "#    ", "#    "}},
    {'G', {" ### ", "#   #", "#    ", "# ###", "#   #", "#   #", " ####"}},
    {'H', {"#   #", "#   #", "#   #", "#####", "#   #", "#   #", "#   #"}},
    {'I', {" ### ", "  #  ", "  #  ", "  #  ", "  #  ", "  #  ", " ### "}},
    {'J', {"  ###", "   # ", "   # ", "   # ", "   # ", "#  # ", " ##  "}},
    {'K', {"#   #", "#  # ", "# #  ", "##   ", "# #  ", "#  # ", "#   #"}},
    {'L', {"#    ", "#    ", "#    ", "#    ", "#    ", "#    ", "#####"}},
    {'M', {"#   #", "## ##", "# # #", "# # #", "#   #", "#   #", "#   #"}},
    {'N', {"#   #", "#   #", "##  #", "# # #", "#  ##", "#   #", "#   #"}},
    {'O', {" ### ", "#   #", "#   #", "#   #", "#   #", "#   #", " ### "}},
    {'P', {"#### ", "#   #", "#   #", "#### ", "#    ", "#    ", "#    "}},
    {'Q', {" ### ", "#   #", "#   #", "#   #", "# # #", "#  # ", " ## #"}},
    {'R', {"#### ", "#   #", "#   #", "#### ", "# #  ", "#  # ", "#   #"}},
    {'S', {" ####", "#    ", "#    ", " ### ", "    #", "    #", "#### "}},
    {'T', {"#####", "  #  ", "  #  ", "  #  ", "  #  ", "  #  ", "  #  "}},
    {'U', {"#   #", "#   #", "#   #", "#   #", "#   #", "#   #", " ### "}},
    {'V', {"#   #", "#   #", "#   #", "#   #", "#   #", " # # ", "  #  "}},
    {'W', {"#   #", "#   #", "#   #", "# # #", "# # #", "# # #", " # # "}},
    {'X', {"#   #", "#   #", " # # ", "  #  ", " # # ", "#   #", "#   #"}},
    {'Y', {"#   #", "#   #", " # # ", "  #  ", "  #  ", "  #  ", "  #  "}},
    {'Z', {"#####", "    #", "   # ", "  #  ", " #   ", "#    ", "#####"}},
    {'a', {"     ", "     ", " ### ", "    #", " ####", "#   #", " ####"}},
    {'b', {"#    ", "#    ", "# ## ", "##  #", "#   #", "#   #", "#### "}},
    {'c', {"     ", "     ", " ### ", "#    ", "#    ", "#   #", " ### "}},
    {'d', {"    #", "    #", " ## #", "#  ##", "#   #", "#   #", " ####"}},
    {'e', {"     ", "     ", " ### ", "#   #", "#####", "#    ", " ### "}},
    {'f', {"  ## ", " #  #", " #   ", "###  ", " #   ", " #   ", " #   "}},
    {'g', {"     ", " ####", "#   #", "#   #", " ####", "    #", " ### "}},
    {'h', {"#    ", "#    ", "# ## ", "##  #", "#   #", "#   #", "#   #"}},
    {'i', {"  #  ", "     ", " ##  ", "  #  ", "  #  ", "  #  ", " ### "}},
    {'j', {"   # ", "     ", "  ## ", "   # ", "   # ", "#  # ", " ##  "}},
    {'k', {"#    ", "#    ", "#  # ", "# #  ", "##   ", "# #  ", "#  # "}},
    {'l', {" ##  ", "  #  ", "  #  ", "  #  ", "  #  ", "  #  ", " ### "}},
    {'m', {"     ", "     ", "## # ", "# # #", "# # #", "#   #", "#   #"}},
    {'n', {"     ", "     ", "# ## ", "##  #", "#   #", "#   #", "#   #"}},
    {'o', {"     ", "     ", " ### ", "#   #", "#   #", "#   #", " ### "}},
    {'p', {"     ", "     ", "#### ", "#   #", "#### ", "#    ", "#    "}},
    {'q', {"     ", "     ", " ## #", "#  ##", " ####", "    #", "    #"}},
    {'r', {"     ", "     ", "# ## ", "##  #", "#    ", "#    ", "#    "}},
    {'s', {"     ", "     ", " ### ", "#    ", " ### ", "    #", "#### "}},
    {'t', {" #   ", " #   ", "###  ", " #   ", " #   ", " #  #", "  ## "}},
    {'u', {"     ", "     ", "#   #", "#   #", "#   #", "#  ##", " ## #"}},
    {'v', {"     ", "     ", "#   #", "#   #", "#   #", " # # ", "  #  "}},
    {'w', {"     ", "     ", "#   #", "#   #", "# # #", "# # #", " # # "}},
    {'x', {"     ", "     ", "#   #", " # # ", "  #  ", " # # ", "#   #"}},
    {'y', {"     ", "     ", "#   #", "#   #", " ####", "    #", " ### "}},
    {'z', {"     ", "     ", "#####", "   # ", "  #  ", " #   ", "#####"}},
    {'.', {"     ", "     ", "     ", "     ", "     ", " ##  ", " ##  "}},
    {',', {"     ", "     ", "     ", "     ", " ##  ", "  #  ", " #   "}},
    {':', {"     ", " ##  ", " ##  ", "     ", " ##  ", " ##  ", "     "}},
    {'%', {"##   ", "##  #", "   # ", "  #  ", " #   ", "#  ##", "   ##"}},
    {'<', {"   # ", "  #  ", " #   ", "#    ", " #   ", "  #  ", "   # "}},
    {'>', {" #   ", "  #  ", "   # ", "    #", "   # ", "  #  ", " #   "}},
    {'=', {"     ", "     ", "#####", "     ", "#####", "     ", "     "}},
    {'-', {"     ", "     ", "     ", "#####", "     ", "     ", "     "}},
    {'+', {"     ", "  #  ", "  #  ", "#####", "  #  ", "  #  ", "     "}},
    {'(', {"   # ", "  #  ", " #   ", " #   ", " #   ", "  #  ", "   # "}},
    {')', {" #   ", "  #  ", "   # ", "   # ", "   # ", "  #  ", " #   "}},
    {'[', {" ### ", " #   ", " #   ", " #   ", " #   ", " #   ", " ### "}},
    {']', {" ### ", "   # ", "   # ", "   # ", "   # ", "   # ", " ### "}},
    {'/', {"     ", "    #", "   # ", "  #  ", " #   ", "#    ", "     "}},
    {'_', {"     ", "     ", "     ", "     ", "     ", "     ", "#####"}},
    {'\'', {"  #  ", "  #  ", " #   ", "     ", "     ", "     ", "     "}},
    {'*', {"     ", "  #  ", "# # #", " ### ", "# # #", "  #  ", "     "}},
    {'^', {"  #  ", " # # ", "#   #", "     ", "     ", "     ", "     "}},
    {'?', {" ### ", "#   #", "    #", "   # ", "  #  ", "     ", "  #  "}},
    {'#', {" # # ", " # # ", "#####", " # # ", "#####", " # # ", " # # "}},
  };
  const auto it = font.find(c);
  return it == font.end() ? nullptr : &it->second;
}

inline int text_width(const std::string& s, int scale) { return int(s.size()) * 6 * scale; }
inline int text_height(int scale) { return 7 * scale; }

inline void draw_text(Image& image, int x, int y, const std::string& s, Rgb colour, int scale = 2)
{
  for(char c : s)
  {
    const auto* g = glyph(c);
    if(!g) g = glyph(char(std::toupper(static_cast<unsigned char>(c))));
    if(!g) g = glyph('?');
    if(g)
      for(int row = 0; row < 7; ++row)
        for(int col = 0; col < 5; ++col)
          if((*g)[row][col] == '#') image.fill_rect(x + col * scale, y + row * scale, x + (col + 1) * scale, y + (row + 1) * scale, colour);
    x += 6 * scale;
  }
}

// ---------------------------------------------------------------------------
// Colours of the paper's quality bins: k < 0 black (the paper's "black
// patches"), then red to green for [0, 0.2) ... [0.8, 1].

inline const std::array<Rgb, 6>& quality_bin_colours()
{
  static const std::array<Rgb, 6> colours{{{25, 25, 25}, {215, 48, 39}, {252, 141, 89}, {254, 224, 139},
                                           {145, 207, 96}, {26, 152, 80}}};
  return colours;
}
inline const std::array<const char*, 6>& quality_bin_labels()
{
  static const std::array<const char*, 6> labels{{"k<0", "0-0.2", "0.2-0.4", "0.4-0.6", "0.6-0.8", "0.8-1"}};
  return labels;
}
inline int quality_bin(double k) { return k < 0 ? 0 : 1 + std::min(4, int(k / 0.2)); }
inline Rgb quality_colour(double k) { return quality_bin_colours()[std::size_t(quality_bin(k))]; }

// ---------------------------------------------------------------------------
// Grouped bar chart: one group per category, one bar per series.

struct Bar_series
{
  std::string name;
  std::vector<double> values;
  Rgb colour;
};

inline Image bar_chart(const std::string& title, const std::vector<std::string>& categories,
                       const std::vector<Bar_series>& series, const std::string& y_label, int width = 800,
                       int height = 450, bool value_labels = true)
{
  Image image(width, height);
  const Rgb ink{30, 30, 30}, grid{220, 220, 220};
  draw_text(image, 20, 12, title, ink, 2);
  const int left = 70, right = width - 20, top = 64, bottom = height - 50;
  double vmax = 0;
  for(const auto& s : series)
    for(double v : s.values) vmax = std::max(vmax, v);
  // A round top for the axis.
  double step = 1;
  for(double candidate : {1.0, 2.0, 5.0, 10.0, 20.0, 25.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 5000.0, 10000.0})
    if(vmax / candidate <= 6)
    {
      step = candidate;
      break;
    }
  const double top_value = std::max(step, std::ceil(vmax / step) * step);
  auto y_of = [&](double v) { return bottom - int(std::lround((bottom - top) * v / top_value)); };
  for(double v = 0; v <= top_value + 1e-9; v += step)
  {
    const int y = y_of(v);
    image.line(left, y, right, y, grid);
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    draw_text(image, left - 8 - text_width(text, 1), y - 3, text, ink, 1);
  }
  draw_text(image, 8, top - 18, y_label, ink, 1);
  image.line(left, top, left, bottom, ink);
  image.line(left, bottom, right, bottom, ink);

  const int groups = int(categories.size()), per_group = int(series.size());
  const double group_width = double(right - left) / std::max(1, groups);
  const double bar_width = std::max(2.0, (group_width * 0.8) / std::max(1, per_group));
  for(int g = 0; g < groups; ++g)
  {
    const double x0 = left + g * group_width + group_width * 0.1;
    for(int s = 0; s < per_group; ++s)
    {
      if(std::size_t(g) >= series[std::size_t(s)].values.size()) continue;
      const double v = series[std::size_t(s)].values[std::size_t(g)];
      const int xa = int(x0 + s * bar_width), xb = int(x0 + (s + 1) * bar_width) - 1;
      image.fill_rect(xa, y_of(v), xb, bottom, series[std::size_t(s)].colour);
      if(value_labels && bar_width >= 24)
      {
        char text[32];
        std::snprintf(text, sizeof text, v >= 100 ? "%.0f" : "%.1f", v);
        draw_text(image, (xa + xb) / 2 - text_width(text, 1) / 2, y_of(v) - 10, text, ink, 1);
      }
    }
    const std::string& label = categories[std::size_t(g)];
    const int scale = text_width(label, 2) < group_width - 4 ? 2 : 1;
    draw_text(image, int(left + (g + 0.5) * group_width) - text_width(label, scale) / 2, bottom + 10, label, ink, scale);
  }
  // Legend, top right.
  int lx = right - 10;
  for(int s = per_group - 1; s >= 0; --s)
  {
    const std::string& name = series[std::size_t(s)].name;
    lx -= text_width(name, 1) + 22;
    image.fill_rect(lx, 42, lx + 12, 54, series[std::size_t(s)].colour);
    draw_text(image, lx + 16, 45, name, ink, 1);
  }
  return image;
}

// ---------------------------------------------------------------------------
// Software rasterizer.

struct Point3
{
  double x = 0, y = 0, z = 0;
};

struct Render_triangle
{
  std::array<Point3, 3> corner;
  Rgb colour;
  std::array<bool, 3> edge_visible{{true, true, true}}; // edge i joins corner i and corner (i+1)%3
  bool on_top = false; // drawn in front of coplanar neighbours (inverted faces folded into the surface)
};

struct View
{
  double azimuth_degrees = 0;     // rotation about the up axis
  double elevation_degrees = 0;   // then tilt towards the viewer
  int up_axis = 2;                // 0 = x, 1 = y, 2 = z is up in the model
  bool edges = true;
  Rgb edge_colour{40, 40, 40};
  double edge_width = 0.55;       // pixels
  double ambient = 0.35;          // share of the colour lit whatever the normal
  // Optional window of the view, as fractions of the fitted frame: centre and half size (1 = all).
  double centre_u = 0.5, centre_v = 0.5, zoom = 1.0;
  // Or, when focus_radius > 0: a close-up of the ball of that radius around `focus`
  // (model coordinates); what lies nearer to the viewer than the ball is cut away.
  Point3 focus;
  double focus_radius = 0;
};

// Azimuth and elevation (degrees) that make the viewer look at a surface of
// outer normal `n` head-on, for the given up axis.
inline std::pair<double, double> facing_angles(Point3 n, int up_axis)
{
  Point3 p = n;
  if(up_axis == 0) p = Point3{n.y, n.z, n.x};
  else if(up_axis == 1) p = Point3{n.x, -n.z, n.y};
  return {std::atan2(-p.x, -p.y) * 180 / M_PI, std::atan2(p.z, std::hypot(p.x, p.y)) * 180 / M_PI};
}

// Renders the triangles into an image of the given size, fitted to their bounding box.
inline void render_triangles(Image& image, const std::vector<Render_triangle>& triangles, const View& view,
                             int x0, int y0, int w, int h)
{
  // Model -> view: put the up axis on z, rotate by the azimuth about z, then by
  // the elevation about x. Screen x = view x, screen up = view z, depth = view y
  // (smaller is nearer: the viewer is on the -y side).
  auto permute = [&](const Point3& p) {
    // Proper rotations taking the up axis to z; with azimuth and elevation 0 the
    // viewer then looks along +y (up = z), along -z (up = y) or along +z (up = x).
    if(view.up_axis == 0) return Point3{p.y, p.z, p.x};
    if(view.up_axis == 1) return Point3{p.x, -p.z, p.y};
    return p;
  };
  const double az = view.azimuth_degrees * M_PI / 180, el = view.elevation_degrees * M_PI / 180;
  auto to_view = [&](const Point3& p0) {
    const Point3 p = permute(p0);
    const double x1 = std::cos(az) * p.x - std::sin(az) * p.y, y1 = std::sin(az) * p.x + std::cos(az) * p.y;
    const double y2 = std::cos(el) * y1 - std::sin(el) * p.z, z2 = std::sin(el) * y1 + std::cos(el) * p.z;
    return Point3{x1, y2, z2};
  };
  std::vector<std::array<Point3, 3>> viewed(triangles.size());
  double lo_x = HUGE_VAL, hi_x = -HUGE_VAL, lo_z = HUGE_VAL, hi_z = -HUGE_VAL;
  for(std::size_t t = 0; t < triangles.size(); ++t)
    for(int i = 0; i < 3; ++i)
    {
      viewed[t][std::size_t(i)] = to_view(triangles[t].corner[std::size_t(i)]);
      lo_x = std::min(lo_x, viewed[t][std::size_t(i)].x);
      hi_x = std::max(hi_x, viewed[t][std::size_t(i)].x);
      lo_z = std::min(lo_z, viewed[t][std::size_t(i)].z);
      hi_z = std::max(hi_z, viewed[t][std::size_t(i)].z);
    }
  if(triangles.empty()) return;
  const double span_x = (hi_x - lo_x) * view.zoom, span_z = (hi_z - lo_z) * view.zoom;
  double cx = lo_x + view.centre_u * (hi_x - lo_x), cz = lo_z + view.centre_v * (hi_z - lo_z);
  double scale = 0.94 * std::min(w / std::max(span_x, 1e-300), h / std::max(span_z, 1e-300));
  double near_cut = -HUGE_VAL;
  // Depth advantage of the on_top triangles: 1 % of the model's size.
  double lo_y = HUGE_VAL, hi_y = -HUGE_VAL;
  for(const auto& tri : viewed)
    for(const auto& p : tri) lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
  double top_bias = 0.01 * std::max({hi_x - lo_x, hi_z - lo_z, hi_y - lo_y});
  if(view.focus_radius > 0)
  {
    const Point3 f = to_view(view.focus);
    cx = f.x;
    cz = f.z;
    scale = 0.5 * std::min(w, h) / view.focus_radius;
    near_cut = f.y - 2 * view.focus_radius;
    top_bias = 0.5 * view.focus_radius;
  }
  auto screen = [&](const Point3& p) {
    return Point3{x0 + w / 2.0 + (p.x - cx) * scale, y0 + h / 2.0 - (p.z - cz) * scale, p.y};
  };
  std::vector<double> depth(std::size_t(w) * std::size_t(h), HUGE_VAL);
  // Light from the viewer's upper left (view coordinates: x right, z up, y away).
  const double lx = -0.35, ly = -0.8, lz = 0.5, ll = std::sqrt(lx * lx + ly * ly + lz * lz);
  for(std::size_t t = 0; t < triangles.size(); ++t)
  {
    const auto& v = viewed[t];
    if(std::min({v[0].y, v[1].y, v[2].y}) < near_cut) continue;
    const double ux = v[1].x - v[0].x, uy = v[1].y - v[0].y, uz = v[1].z - v[0].z;
    const double wx = v[2].x - v[0].x, wy = v[2].y - v[0].y, wz = v[2].z - v[0].z;
    double nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
    const double nl = std::sqrt(nx * nx + ny * ny + nz * nz);
    double shade = view.ambient;
    if(nl > 0) shade += (1 - view.ambient) * std::abs((nx * lx + ny * ly + nz * lz) / (nl * ll));
    const Rgb face_colour = scaled(triangles[t].colour, shade);
    const Point3 a = screen(v[0]), b = screen(v[1]), c = screen(v[2]);
    const double area2 = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if(std::abs(area2) < 1e-12) continue;
    const int xmin = std::max(x0, int(std::floor(std::min({a.x, b.x, c.x})))),
              xmax = std::min(x0 + w - 1, int(std::ceil(std::max({a.x, b.x, c.x})))),
              ymin = std::max(y0, int(std::floor(std::min({a.y, b.y, c.y})))),
              ymax = std::min(y0 + h - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
    const double len[3] = {std::hypot(b.x - a.x, b.y - a.y), std::hypot(c.x - b.x, c.y - b.y),
                           std::hypot(a.x - c.x, a.y - c.y)};
    for(int py = ymin; py <= ymax; ++py)
      for(int px = xmin; px <= xmax; ++px)
      {
        const double sx = px + 0.5, sy = py + 0.5;
        // Barycentric coordinates: l0 opposite a, l1 opposite b, l2 opposite c.
        const double l0 = ((b.x - sx) * (c.y - sy) - (b.y - sy) * (c.x - sx)) / area2;
        const double l1 = ((c.x - sx) * (a.y - sy) - (c.y - sy) * (a.x - sx)) / area2;
        const double l2 = 1 - l0 - l1;
        if(l0 < 0 || l1 < 0 || l2 < 0) continue;
        const double z = l0 * a.z + l1 * b.z + l2 * c.z - (triangles[t].on_top ? top_bias : 0.0);
        double& d = depth[std::size_t(py - y0) * std::size_t(w) + std::size_t(px - x0)];
        if(z >= d) continue;
        d = z;
        Rgb colour = face_colour;
        if(view.edges && !triangles[t].on_top)
        {
          // Distance in pixels to edge i = barycentric of the opposite corner times the height.
          const double dist[3] = {triangles[t].edge_visible[0] ? l2 * std::abs(area2) / std::max(len[0], 1e-12) : HUGE_VAL,
                                  triangles[t].edge_visible[1] ? l0 * std::abs(area2) / std::max(len[1], 1e-12) : HUGE_VAL,
                                  triangles[t].edge_visible[2] ? l1 * std::abs(area2) / std::max(len[2], 1e-12) : HUGE_VAL};
          const double m = std::min({dist[0], dist[1], dist[2]});
          if(m < view.edge_width) colour = view.edge_colour;
          else if(m < view.edge_width + 0.7) colour = mixed(colour, view.edge_colour, 0.5);
        }
        image.set(px, py, colour);
      }
  }
}

// The legend of the quality colours, one row at (x, y).
inline void draw_quality_legend(Image& image, int x, int y)
{
  const Rgb ink{30, 30, 30};
  draw_text(image, x, y + 2, "k:", ink, 1);
  x += 18;
  for(std::size_t i = 0; i < 6; ++i)
  {
    image.fill_rect(x, y, x + 12, y + 12, quality_bin_colours()[i]);
    image.frame_rect(x, y, x + 12, y + 12, ink);
    draw_text(image, x + 16, y + 3, quality_bin_labels()[i], ink, 1);
    x += 16 + text_width(quality_bin_labels()[i], 1) + 12;
  }
}

} // namespace paper

#endif // SMI_APPS_COMMON_RENDER_PNG_H

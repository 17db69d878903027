// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Pictures of meshes coloured by signed quality, for `meshimprove render` and
// `meshimprove smooth --png`: the software rasterizer of apps/common/render_png.h
// (shared with the paper's figures), one panel per mesh, side by side, with
// the colour scale of the paper's quality bins below.
//
// The view depends on the mesh only, so the same mesh always gives the same
// picture: orthographic, with "up" the coordinate axis onto whose normal
// plane the faces project with the largest area (a height field z = f(x, y)
// is seen from above, whatever its heights), turned by 30 degrees about it and
// looking down on it from 50 degrees; flat shading with one light, a z-buffer,
// the edges drawn when the faces cover some 60 pixels each on average. Inverted faces (k < 0) are black and drawn in front of the faces
// they fold onto, so that they are never hidden.

#ifndef MESHIMPROVE_RENDER_MESH_H
#define MESHIMPROVE_RENDER_MESH_H

#include "mesh_io.h"
#include "render_png.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace meshimprove {

// One panel: a mesh, the signed quality of each of its faces (in the order of
// mesh.faces(); NaN where it is not defined: grey) and a caption.
struct Picture_panel
{
  const Mesh* mesh = nullptr;
  std::vector<double> quality;
  std::string caption;
};

// The view of the pictures for `mesh`, see the file comment.
inline paper::View picture_view(const Mesh& mesh)
{
  // The absolute vector areas of the faces (fans from their first corner), summed.
  double projected[3] = {0, 0, 0};
  std::vector<Point> corners;
  for(Mesh::Face_index f : mesh.faces())
  {
    corners.clear();
    for(Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) corners.push_back(mesh.point(v));
    double area[3] = {0, 0, 0};
    for(std::size_t i = 1; i + 1 < corners.size(); ++i)
    {
      const auto n = CGAL::cross_product(corners[i] - corners[0], corners[i + 1] - corners[0]);
      for(int k = 0; k < 3; ++k) area[k] += CGAL::to_double(n[k]);
    }
    for(int k = 0; k < 3; ++k) projected[k] += std::abs(area[k]);
  }
  int up = 2; // z on ties: the usual up axis
  for(int k = 1; k >= 0; --k)
    if(projected[k] > projected[up] * (1 + 1e-9)) up = k;
  paper::View view;
  view.up_axis = up;
  view.azimuth_degrees = 30;
  view.elevation_degrees = 50;
  view.edges = true;
  return view;
}

inline paper::Rgb picture_colour(double k)
{
  return std::isnan(k) ? paper::Rgb{170, 170, 170} : paper::quality_colour(k);
}

// The faces of `panel` as triangles: a fan per face, the inner diagonals hidden.
inline std::vector<paper::Render_triangle> picture_triangles(const Picture_panel& panel)
{
  std::vector<paper::Render_triangle> triangles;
  triangles.reserve(panel.mesh->number_of_faces() * 2);
  std::vector<paper::Point3> corners;
  std::size_t index = 0;
  for(Mesh::Face_index f : panel.mesh->faces())
  {
    const double k = index < panel.quality.size() ? panel.quality[index] : std::nan("");
    ++index;
    corners.clear();
    for(Mesh::Vertex_index v : CGAL::vertices_around_face(panel.mesh->halfedge(f), *panel.mesh))
    {
      const Point& p = panel.mesh->point(v);
      corners.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
    }
    for(std::size_t i = 1; i + 1 < corners.size(); ++i)
    {
      paper::Render_triangle t;
      t.corner = {corners[0], corners[i], corners[i + 1]};
      t.colour = picture_colour(k);
      t.on_top = k < 0;
      t.edge_visible = {i == 1, true, i + 2 == corners.size()};
      triangles.push_back(t);
    }
  }
  return triangles;
}

// The panels side by side in a `width` x `height` picture, under `title`,
// with the colour scale at the bottom; the bytes of its PNG file (empty when
// zlib fails). All panels are seen in `view`.
inline std::vector<std::uint8_t> picture_png(const std::vector<Picture_panel>& panels, const paper::View& view,
                                             const std::string& title, int width, int height)
{
  paper::Image image(width, height);
  const paper::Rgb ink{30, 30, 30};
  paper::draw_text(image, 12, 10, title, ink, 2);
  const int n = (std::max)(1, int(panels.size()));
  const int top = 34, bottom = height - 28, panel_width = width / n;
  for(int i = 0; i < int(panels.size()); ++i)
  {
    const Picture_panel& panel = panels[std::size_t(i)];
    const int x0 = i * panel_width;
    // First without edges, to see how many pixels the faces cover: edges
    // closer than some 8 pixels would paint the panel dark.
    const std::vector<paper::Render_triangle> triangles = picture_triangles(panel);
    const int px = x0 + 4, py = top + 16, pw = panel_width - 8, ph = bottom - top - 20;
    paper::View v = view;
    v.edges = false;
    paper::render_triangles(image, triangles, v, px, py, pw, ph);
    std::size_t covered = 0;
    for(int y = py; y < py + ph; ++y)
      for(int x = px; x < px + pw; ++x)
      {
        const paper::Rgb c = image.get(x, y);
        covered += !(c.r == 255 && c.g == 255 && c.b == 255);
      }
    if(view.edges && covered >= 60 * panel.mesh->number_of_faces())
    {
      v.edges = true;
      paper::render_triangles(image, triangles, v, px, py, pw, ph);
    }
    paper::draw_text(image, x0 + 8, top + 2, panel.caption, ink, 1);
  }
  paper::draw_quality_legend(image, 12, height - 20);
  return image.png_bytes();
}

// "min k 0.123  mean k 0.456  inverted 7" for a caption; "quality n/a" when
// the quality is not `defined` (a face that is neither a triangle nor a quad).
inline std::string quality_caption(const std::vector<double>& quality, bool defined)
{
  if(!defined) return "quality n/a (not only triangles and quads)";
  if(quality.empty()) return "no faces";
  double lo = HUGE_VAL, sum = 0;
  std::size_t inverted = 0;
  for(double k : quality)
  {
    lo = (std::min)(lo, k);
    sum += k;
    inverted += k < 0;
  }
  char text[128];
  std::snprintf(text, sizeof(text), "min k %.3f  mean k %.3f  inverted %zu", lo, sum / double(quality.size()), inverted);
  return text;
}

} // namespace meshimprove

#endif // MESHIMPROVE_RENDER_MESH_H

// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Improves a surface mesh with five passes of Trapezium Drawing and prints what
// changed.
//
//   trapezium_drawing_example [INPUT [OUTPUT]]
//
// INPUT is any mesh file CGAL reads (OFF, OBJ, PLY, STL, ...) made of triangles
// and/or quadrilaterals; without it, a jittered grid of the cubic surface
// z = 4x^3 + 6y^3 is generated, jittered enough that some of its faces are
// folded over. OUTPUT defaults to trapezium_drawing_result.off.
//
// The paper's rule keeps a move only when the worst face around the vertex
// gets better, so the smallest quality rises; the mean need not (on a grid
// jittered by 0.2 grid steps it stays where it was). The qualities printed here
// are measured on each mesh alone: the quality check works in the frame of the
// input's face normals, where no face turns over, and a face nearly on edge in
// one frame can have a negative quality in the other.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>

#include <CGAL/Surface_mesh_improvement/generators.h>
#include <CGAL/Surface_mesh_improvement/signed_quality.h>
#include <CGAL/Surface_mesh_improvement/trapezium_drawing.h>

#include <algorithm>
#include <iostream>
#include <stdexcept>
#include <string>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using face_descriptor = Mesh::Face_index;

namespace SMI = CGAL::Surface_mesh_improvement;

// Smallest and mean signed quality of the faces, and how many are inverted.
struct Quality_summary { double min = 1, mean = 0; std::size_t inverted = 0; };

Quality_summary measure(Mesh& mesh)
{
  auto quality = mesh.add_property_map<face_descriptor, double>("f:signed_quality", 0.).first;
  SMI::face_signed_qualities(mesh, quality);
  Quality_summary s;
  for(face_descriptor f : faces(mesh))
  {
    s.min = (std::min)(s.min, quality[f]);
    s.mean += quality[f];
    if(quality[f] < 0) ++s.inverted;
  }
  if(!is_empty(mesh)) s.mean /= double(num_faces(mesh));
  mesh.remove_property_map(quality);
  return s;
}

int main(int argc, char* argv[])
{
  const std::string output = argc > 2 ? argv[2] : "trapezium_drawing_result.off";
  Mesh mesh;
  if(argc > 1)
  {
    if(!CGAL::IO::read_polygon_mesh(argv[1], mesh) || is_empty(mesh))
    {
      std::cerr << "Cannot read a polygon mesh from " << argv[1] << "\n";
      return 1;
    }
  }
  else
  {
    // 32 x 32 cells, interior vertices moved by up to 0.45 grid steps: 25 faces folded.
    SMI::make_height_field_grid(32, SMI::cubic_surface_height, 0.45, /*seed=*/1, mesh);
  }
  std::cout << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces\n";

  try
  {
    const Quality_summary before = measure(mesh);

    //! [trapezium drawing]
    const SMI::Improvement_report report =
      SMI::trapezium_drawing(mesh, CGAL::parameters::number_of_iterations(5));
    //! [trapezium drawing]

    const Quality_summary after = measure(mesh);

    std::cout << report.number_of_free_vertices << " free vertices\n";
    for(std::size_t pass = 0; pass < report.number_of_passes(); ++pass)
      std::cout << "pass " << pass + 1 << ": " << report.moved_vertices_per_pass[pass] << " moved, "
                << report.rejected_moves_per_pass[pass] << " refused by the quality check\n"; // (or a bound)
    std::cout << "signed quality before: min " << before.min << ", mean " << before.mean << ", inverted "
              << before.inverted << "\n"
              << "signed quality after:  min " << after.min << ", mean " << after.mean << ", inverted "
              << after.inverted << "\n";
  }
  catch(const std::invalid_argument& e) // a face that is neither a triangle nor a quad
  {
    std::cerr << "Cannot improve this mesh: " << e.what() << "\n";
    return 1;
  }

  if(!CGAL::IO::write_polygon_mesh(output, mesh, CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "Cannot write " << output << "\n";
    return 1;
  }
  std::cout << "result written to " << output << "\n";
  return 0;
}

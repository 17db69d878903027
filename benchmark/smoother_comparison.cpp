// Speed of TD against the other smoothers a CGAL user can call, on copies of
// the same mesh in one process. Usage:
//   smoother_comparison MESH [--subdivisions S] [--passes P] [--only td]
// MESH is subdivided S times with Loop's scheme (default 3), then each smoother
// runs P passes (default 5). Prints vertex-iterations per second and the ratio
// to single-threaded TD, and the peak resident memory of the process.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/angle_and_area_smoothing.h>
#include <CGAL/Polygon_mesh_processing/tangential_relaxation.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_improvement/laplacian_smoothing.h>
#include <CGAL/Surface_mesh_improvement/trapezium_drawing.h>
#include <CGAL/subdivision_method_3.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif
#ifdef SMI_WITH_OPENMESH
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Smoother/JacobiLaplaceSmootherT.hh>
#endif

#include <sys/resource.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace SMI = CGAL::Surface_mesh_improvement;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

namespace {

double seconds_of(const std::function<void()>& job)
{
  const auto start = std::chrono::steady_clock::now();
  job();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double peak_resident_mib()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;
}

} // namespace

int main(int argc, char** argv)
{
  if(argc < 2)
  {
    std::cerr << "usage: smoother_comparison MESH [--subdivisions S] [--passes P] [--only td]\n";
    return 1;
  }
  unsigned subdivisions = 3, passes = 5;
  bool only_td = false;
  for(int i = 2; i < argc; ++i)
  {
    if(!std::strcmp(argv[i], "--subdivisions") && i + 1 < argc) subdivisions = unsigned(std::atoi(argv[++i]));
    else if(!std::strcmp(argv[i], "--passes") && i + 1 < argc) passes = unsigned(std::atoi(argv[++i]));
    else if(!std::strcmp(argv[i], "--only") && i + 1 < argc) only_td = std::string(argv[++i]) == "td";
  }
  Mesh base;
  if(!PMP::IO::read_polygon_mesh(argv[1], base) || is_empty(base))
  {
    std::cerr << "cannot read " << argv[1] << "\n";
    return 2;
  }
  if(subdivisions > 0) CGAL::Subdivision_method_3::Loop_subdivision(base, CGAL::parameters::number_of_iterations(subdivisions));
  const double vertex_iterations = double(num_vertices(base)) * passes;
  std::cout << "mesh: " << argv[1] << ", " << subdivisions << " Loop subdivisions, " << num_vertices(base)
            << " vertices, " << num_faces(base) << " faces; " << passes << " passes\n"
            << "memory after building the mesh: " << std::fixed << std::setprecision(1) << peak_resident_mib()
            << " MiB peak resident\n";

  struct Row { std::string name; double seconds; };
  std::vector<Row> rows;
  auto run = [&](const std::string& name, const std::function<void(Mesh&)>& smooth) {
    Mesh m = base;
    rows.push_back({name, seconds_of([&] { smooth(m); })});
    std::cout << "  " << std::left << std::setw(44) << name << std::right << std::setw(9) << std::setprecision(3)
              << rows.back().seconds << " s  " << std::setw(7) << std::setprecision(2)
              << vertex_iterations / rows.back().seconds / 1e6 << " M vertex-iterations/s  peak "
              << std::setprecision(1) << peak_resident_mib() << " MiB" << std::endl;
  };

  SMI::Improvement_report td_report;
  run("TD, quality check, 1 thread", [&](Mesh& m) {
    td_report = SMI::trapezium_drawing(m, CGAL::parameters::number_of_iterations(passes));
  });
  std::cout << "    TD moves per pass (moved / refused of " << td_report.number_of_free_vertices << " free vertices):";
  for(std::size_t p = 0; p < td_report.moved_vertices_per_pass.size(); ++p)
    std::cout << " " << td_report.moved_vertices_per_pass[p] << "/" << td_report.rejected_moves_per_pass[p];
  std::cout << std::endl;
#ifdef CGAL_LINKED_WITH_TBB
  run("TD, quality check, 2 threads", [&](Mesh& m) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    SMI::trapezium_drawing<CGAL::Parallel_tag>(m, CGAL::parameters::number_of_iterations(passes));
  });
#endif
  if(!only_td)
  {
    run("Laplacian (this package), 1 thread", [&](Mesh& m) {
      SMI::laplacian_smoothing(m, CGAL::parameters::number_of_iterations(passes));
    });
    run("CGAL tangential_relaxation", [&](Mesh& m) {
      PMP::tangential_relaxation(m, CGAL::parameters::number_of_iterations(passes));
    });
    run("CGAL angle_and_area_smoothing (defaults)", [&](Mesh& m) {
      PMP::angle_and_area_smoothing(m, CGAL::parameters::number_of_iterations(passes));
    });
#ifdef SMI_WITH_OPENMESH
    {
      using OM = OpenMesh::TriMesh_ArrayKernelT<>;
      OM om;
      std::vector<OM::VertexHandle> handles;
      for(auto v : vertices(base))
        handles.push_back(om.add_vertex(OM::Point(float(base.point(v).x()), float(base.point(v).y()), float(base.point(v).z()))));
      for(auto f : faces(base))
      {
        std::vector<OM::VertexHandle> c;
        for(auto v : CGAL::vertices_around_face(halfedge(f, base), base)) c.push_back(handles[std::size_t(v)]);
        om.add_face(c);
      }
      om.request_vertex_normals();
      om.request_face_normals();
      om.update_normals();
      rows.push_back({"OpenMesh JacobiLaplaceSmootherT (tangential, C0)", seconds_of([&] {
                        OpenMesh::Smoother::JacobiLaplaceSmootherT<OM> smoother(om);
                        smoother.initialize(OpenMesh::Smoother::SmootherT<OM>::Tangential,
                                            OpenMesh::Smoother::SmootherT<OM>::C0);
                        smoother.smooth(passes);
                      })});
      std::cout << "  " << std::left << std::setw(44) << rows.back().name << std::right << std::setw(9)
                << std::setprecision(3) << rows.back().seconds << " s  " << std::setw(7) << std::setprecision(2)
                << vertex_iterations / rows.back().seconds / 1e6 << " M vertex-iterations/s  peak "
                << std::setprecision(1) << peak_resident_mib() << " MiB" << std::endl;
    }
#endif
  }
  std::cout << "\n| smoother | seconds | M vertex-iterations/s | TD (1 thread) speed / this |\n|---|---:|---:|---:|\n";
  for(const Row& r : rows)
    std::cout << "| " << r.name << " | " << std::setprecision(3) << r.seconds << " | " << std::setprecision(2)
              << vertex_iterations / r.seconds / 1e6 << " | " << std::setprecision(2) << r.seconds / rows.front().seconds
              << " |\n";
  return 0;
}

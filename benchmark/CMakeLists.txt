# Speed and memory of the smoothers: plain drivers, not tests (see benchmark/RESULTS.md; scripts/bench.sh runs it).
add_executable(smoother_comparison smoother_comparison.cpp)
target_link_libraries(smoother_comparison PRIVATE CGAL::Surface_mesh_improvement)
# std::thread, for the round trip of a cache line between two CPUs.
find_package(Threads REQUIRED)
target_link_libraries(smoother_comparison PRIVATE Threads::Threads)
if(TARGET CGAL::TBB_support)
  target_link_libraries(smoother_comparison PRIVATE CGAL::TBB_support)
endif()
# Eigen runs the jet fits of the `projection(Projection::JET)` row (CGAL::Monge_via_jet_fitting);
# without it that row is left out.
find_package(Eigen3 3.3 QUIET NO_MODULE)
include(CGAL_Eigen3_support)
if(TARGET CGAL::Eigen3_support)
  target_link_libraries(smoother_comparison PRIVATE CGAL::Eigen3_support)
else()
  message(STATUS "Eigen 3.3 not found: smoother_comparison is built without its jet projection row")
endif()
# OpenMesh, when Debian's libopenmesh-dev is installed, as a peer to compare with.
find_path(SMI_OPENMESH_INCLUDE_DIR OpenMesh/Tools/Smoother/JacobiLaplaceSmootherT.hh)
find_library(SMI_OPENMESH_CORE OpenMeshCore)
find_library(SMI_OPENMESH_TOOLS OpenMeshTools)
if(SMI_OPENMESH_INCLUDE_DIR AND SMI_OPENMESH_CORE AND SMI_OPENMESH_TOOLS)
  target_compile_definitions(smoother_comparison PRIVATE SMI_WITH_OPENMESH)
  target_include_directories(smoother_comparison PRIVATE ${SMI_OPENMESH_INCLUDE_DIR})
  target_link_libraries(smoother_comparison PRIVATE ${SMI_OPENMESH_TOOLS} ${SMI_OPENMESH_CORE})
endif()

# The paper's experiments (tables and figures of Sections 4 and 5): see benchmark/paper/.
add_subdirectory(paper)
add_subdirectory(features)

# The driver of scripts/compare.sh, which builds it against two revisions of include/.
# Built here with this tree's headers on both sides, so that it keeps compiling
# (the namespace of side B renamed, as the script does).
add_executable(compare_driver compare/compare_driver.cpp compare/compare_side.cpp compare/compare_side_b.cpp)
target_link_libraries(compare_driver PRIVATE CGAL::Surface_mesh_improvement)
if(TARGET CGAL::TBB_support)
  target_link_libraries(compare_driver PRIVATE CGAL::TBB_support)
endif()

# meshimprove: the command-line front end of the package.
add_executable(meshimprove
  main.cpp
  cli_args.h
  mesh_io.h
  output_file.h
  progress.h
  quality_stats.h
  render_mesh.h
  smoothing_methods.h
  ../common/render_png.h)
target_link_libraries(meshimprove PRIVATE CGAL::Surface_mesh_improvement)
# render_png.h, the rasterizer shared with the paper's figures (benchmark/paper/).
target_include_directories(meshimprove PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
# With TBB, smooth runs on up to --threads threads (the library's result does
# not depend on the number of threads); without it, on one.
if(TARGET CGAL::TBB_support)
  target_link_libraries(meshimprove PRIVATE CGAL::TBB_support)
endif()
# zlib compresses the pictures of `render` and `smooth --png` (Debian:
# zlib1g-dev); without it, those two say so and exit with code 1.
find_package(ZLIB QUIET)
if(ZLIB_FOUND)
  target_link_libraries(meshimprove PRIVATE ZLIB::ZLIB)
  target_compile_definitions(meshimprove PRIVATE MESHIMPROVE_WITH_PNG)
else()
  message(STATUS "zlib not found: meshimprove is built without picture output (install zlib1g-dev)")
endif()
# Eigen runs the jet fits of `smooth --project jet` (CGAL::Monge_via_jet_fitting);
# without it, --project jet says so and exits with code 1.
find_package(Eigen3 3.3 QUIET NO_MODULE)
include(CGAL_Eigen3_support)
if(TARGET CGAL::Eigen3_support)
  target_link_libraries(meshimprove PRIVATE CGAL::Eigen3_support)
else()
  message(STATUS "Eigen 3.3 not found: meshimprove is built without --project jet (install libeigen3-dev)")
endif()
target_compile_definitions(meshimprove PRIVATE MESHIMPROVE_VERSION="${PROJECT_VERSION}")
install(TARGETS meshimprove)

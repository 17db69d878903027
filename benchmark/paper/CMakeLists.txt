# The experiments of the paper's Sections 4 and 5 (and of issue 9): one driver
# that writes the tables (Markdown, CSV, JSON) and the PNG figures; scripts/paper.sh runs it.
# zlib compresses the PNG files (Debian: zlib1g-dev); without it the driver is skipped.
find_package(ZLIB)
if(ZLIB_FOUND)
  add_executable(paper_experiments paper_experiments.cpp)
  target_link_libraries(paper_experiments PRIVATE CGAL::Surface_mesh_improvement ZLIB::ZLIB)
  # render_png.h lives in apps/common/, shared with the meshimprove tool.
  target_include_directories(paper_experiments PRIVATE ${PROJECT_SOURCE_DIR}/apps/common)
  # Projection::JET (issue 9) fits jets on Eigen; without it the TD + jet columns are left out.
  find_package(Eigen3 3.3 QUIET NO_MODULE)
  if(TARGET Eigen3::Eigen)
    include(CGAL_Eigen3_support)
    target_link_libraries(paper_experiments PRIVATE CGAL::Eigen3_support)
  else()
    message(STATUS "Eigen 3.3 not found: paper_experiments runs without the TD + jet columns (install libeigen3-dev)")
  endif()
  # OpenMesh's smoother as a peer in issue 9's table, when Debian's libopenmesh-dev
  # is installed (found by benchmark/CMakeLists.txt for smoother_comparison).
  if(SMI_OPENMESH_INCLUDE_DIR AND SMI_OPENMESH_CORE AND SMI_OPENMESH_TOOLS)
    target_compile_definitions(paper_experiments PRIVATE SMI_WITH_OPENMESH)
    target_include_directories(paper_experiments PRIVATE ${SMI_OPENMESH_INCLUDE_DIR})
    target_link_libraries(paper_experiments PRIVATE ${SMI_OPENMESH_TOOLS} ${SMI_OPENMESH_CORE})
  endif()
else()
  message(STATUS "zlib not found: benchmark/paper/paper_experiments is not built (install zlib1g-dev)")
endif()

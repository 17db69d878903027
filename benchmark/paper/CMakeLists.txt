# The experiments of the paper's Sections 4 and 5: one driver that writes the
# tables (Markdown, CSV, JSON) and the PNG figures; scripts/paper.sh runs it.
# zlib compresses the PNG files (Debian: zlib1g-dev); without it the driver is skipped.
find_package(ZLIB)
if(ZLIB_FOUND)
  add_executable(paper_experiments paper_experiments.cpp)
  target_link_libraries(paper_experiments PRIVATE CGAL::Surface_mesh_improvement ZLIB::ZLIB)
  # render_png.h lives in apps/common/, shared with the meshimprove tool.
  target_include_directories(paper_experiments PRIVATE ${PROJECT_SOURCE_DIR}/apps/common)
else()
  message(STATUS "zlib not found: benchmark/paper/paper_experiments is not built (install zlib1g-dev)")
endif()

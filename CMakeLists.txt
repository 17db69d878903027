cmake_minimum_required(VERSION 3.16)
project(Surface_mesh_improvement VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Surface mesh improvement by node movement: Trapezium Drawing and its baselines, for CGAL")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# CGAL's own CMake would otherwise override the build type warnings.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)
# TBB is optional: with it, the smoothers run the tiles of each round in parallel
# (ConcurrencyTag = CGAL::Parallel_tag). Users link CGAL::TBB_support themselves, as in CGAL.
find_package(TBB QUIET)
include(CGAL_TBB_support)

option(SMI_BUILD_TESTS "Build the test suite" ON)
option(SMI_BUILD_EXAMPLES "Build the examples" ON)
option(SMI_BUILD_APPS "Build the meshimprove command-line tool" ON)
option(SMI_BUILD_BENCHMARKS "Build the benchmarks" OFF)
option(SMI_BUILD_FUZZERS "Build the libFuzzer targets (test/fuzz; needs clang)" OFF)
if(SMI_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SMI_BUILD_FUZZERS needs clang (libFuzzer), but the C++ compiler is "
                        "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER}: configure a fresh build folder with "
                        "-DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz.sh does)")
  endif()
  if(NOT SMI_BUILD_TESTS)
    message(FATAL_ERROR "SMI_BUILD_FUZZERS needs SMI_BUILD_TESTS=ON (the fuzz targets live in test/fuzz)")
  endif()
endif()

# The package: header only.
add_library(Surface_mesh_improvement INTERFACE)
add_library(CGAL::Surface_mesh_improvement ALIAS Surface_mesh_improvement)
set_target_properties(Surface_mesh_improvement PROPERTIES EXPORT_NAME Surface_mesh_improvement)
target_include_directories(Surface_mesh_improvement INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(Surface_mesh_improvement INTERFACE CGAL::CGAL)
target_compile_features(Surface_mesh_improvement INTERFACE cxx_std_17)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(SMI_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Surface_mesh_improvement)
install(TARGETS Surface_mesh_improvement EXPORT Surface_mesh_improvementTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT Surface_mesh_improvementTargets NAMESPACE CGAL:: DESTINATION ${SMI_CMAKE_DIR})
configure_package_config_file(cmake/Surface_mesh_improvementConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_improvementConfig.cmake INSTALL_DESTINATION ${SMI_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_improvementConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_improvementConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_improvementConfigVersion.cmake
        DESTINATION ${SMI_CMAKE_DIR})

if(SMI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(SMI_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(SMI_BUILD_APPS)
  add_subdirectory(apps/meshimprove)
endif()
if(SMI_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()

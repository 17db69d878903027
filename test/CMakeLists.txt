find_package(GTest REQUIRED)
include(GoogleTest)

# Real meshes from Debian's libcgal-demo, extracted at configure time when the
# package is installed; the tests that use them skip otherwise.
set(SMI_CGAL_DEMO_ARCHIVE "/usr/share/doc/libcgal-demo/data.tar.gz" CACHE FILEPATH
    "Debian's libcgal-demo data archive (optional test meshes)")
set(SMI_TEST_DATA_DIR ${CMAKE_CURRENT_BINARY_DIR}/data)
if(EXISTS ${SMI_CGAL_DEMO_ARCHIVE} AND NOT EXISTS ${SMI_TEST_DATA_DIR}/data/meshes/mannequin-devil.off)
  file(MAKE_DIRECTORY ${SMI_TEST_DATA_DIR})
  execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf ${SMI_CGAL_DEMO_ARCHIVE}
                          data/meshes/mannequin-devil.off data/meshes/elephant.off data/meshes/fandisk.off
                          data/meshes/cylinder_locally_refined.off
                  WORKING_DIRECTORY ${SMI_TEST_DATA_DIR} RESULT_VARIABLE smi_untar)
endif()

# One executable for the whole library suite: CGAL headers compile slowly.
add_executable(smi_tests
  test_signed_quality.cpp
  test_trapezium_drawing.cpp
  test_engine_invariants.cpp
  test_quad_meshes.cpp
  test_baselines.cpp
  test_measures.cpp
  test_parallel_and_compact.cpp
  test_engine_options.cpp
  test_projection.cpp
  test_properties.cpp
  test_quality_variants.cpp
  test_named_parameters.cpp)
target_link_libraries(smi_tests PRIVATE CGAL::Surface_mesh_improvement GTest::gtest_main)
# Compiled as two unity sources of six test files each: the CGAL headers are
# parsed twice instead of eleven times, one source per core of the CI machine
# (the suite builds in about 2.3 min on 2 cores instead of about 5.5).
# -DSMI_UNITY_TESTS=OFF compiles file by file, e.g. to check that each test
# file includes what it uses.
option(SMI_UNITY_TESTS "Build the library test suite as unity sources" ON)
if(SMI_UNITY_TESTS)
  set_target_properties(smi_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
endif()
if(TARGET CGAL::TBB_support)
  target_link_libraries(smi_tests PRIVATE CGAL::TBB_support)
endif()
# Projection::JET fits jets with CGAL::Monge_via_jet_fitting, on Eigen.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
target_link_libraries(smi_tests PRIVATE CGAL::Eigen3_support)
target_compile_definitions(smi_tests PRIVATE
  SMI_CGAL_DEMO_MESHES="${SMI_TEST_DATA_DIR}/data/meshes"
  SMI_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
gtest_discover_tests(smi_tests DISCOVERY_TIMEOUT 60)

# The fuzz target's seed corpus (with the inputs the fuzzer found) replayed in
# the ordinary build: every invariant the fuzzer checks, on every CI run.
add_executable(fuzz_corpus_replay fuzz/fuzz_read_smooth.cpp fuzz/replay_corpus.cpp)
target_include_directories(fuzz_corpus_replay PRIVATE ${PROJECT_SOURCE_DIR}/apps/meshimprove)
target_link_libraries(fuzz_corpus_replay PRIVATE CGAL::Surface_mesh_improvement)
add_test(NAME fuzz.corpus_replay COMMAND fuzz_corpus_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)

# Tests of the command-line tool and of the installed package, each in its own folder.
if(SMI_BUILD_APPS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
if(SMI_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/install/CMakeLists.txt)
  add_subdirectory(install)
endif()

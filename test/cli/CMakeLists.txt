# Tests of the meshimprove command-line tool: they run the built binary, as a
# user would, and check its files, output and exit codes; and of its OFF
# and PLY readers, which need no CGAL. No CGAL header here, so that this test builds
# in seconds.
add_executable(cli_tests test_meshimprove_cli.cpp test_hostile_input.cpp test_off_reader.cpp test_ply_reader.cpp)
target_include_directories(cli_tests PRIVATE "${PROJECT_SOURCE_DIR}/apps/meshimprove")
target_link_libraries(cli_tests PRIVATE GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE
  MESHIMPROVE="$<TARGET_FILE:meshimprove>"
  CLI_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
# The tests run the binary, so it must be built first.
add_dependencies(cli_tests meshimprove)
gtest_discover_tests(cli_tests TEST_PREFIX "cli." DISCOVERY_TIMEOUT 60)

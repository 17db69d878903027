# libFuzzer target over meshimprove's reader and TD (see fuzz_read_smooth.cpp);
# built with SMI_BUILD_FUZZERS=ON and clang, run by scripts/fuzz.sh.
add_executable(fuzz_read_smooth fuzz_read_smooth.cpp)
target_include_directories(fuzz_read_smooth PRIVATE ${PROJECT_SOURCE_DIR}/apps/meshimprove)
target_link_libraries(fuzz_read_smooth PRIVATE CGAL::Surface_mesh_improvement)
set(SMI_FUZZ_SANITIZERS "fuzzer,address,undefined" CACHE STRING "-fsanitize= list of the fuzz targets")
target_compile_options(fuzz_read_smooth PRIVATE -fsanitize=${SMI_FUZZ_SANITIZERS} -fno-sanitize-recover=all
                                                -fno-omit-frame-pointer -g)
target_link_options(fuzz_read_smooth PRIVATE -fsanitize=${SMI_FUZZ_SANITIZERS})

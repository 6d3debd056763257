# libFuzzer target for the diagram loader and builder (FLOTILLA_BUILD_FUZZER, Clang only).
# Run it with scripts/fuzz.sh SECONDS.
add_executable(flotilla_fuzz_loader load_diagram_fuzzer.cpp)
target_link_libraries(flotilla_fuzz_loader PRIVATE flotilla_blocks flotilla_framework
                      flotilla_warnings)
target_compile_definitions(flotilla_fuzz_loader PRIVATE
  FLOTILLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(flotilla_fuzz_loader PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(flotilla_fuzz_loader PRIVATE -fsanitize=fuzzer,address,undefined)

# The hand-fused baseline: the five-vessel PNDSC formation's right-hand side written as one
# C++ function (no blocks, no diagram), integrated by CVODE with Flotilla's settings.
file(GLOB FLOTILLA_BASELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/baseline/*.cpp)
if(FLOTILLA_BASELINE_SOURCES)
  add_library(flotilla_baseline STATIC ${FLOTILLA_BASELINE_SOURCES})
  flotilla_unity_build(flotilla_baseline)
  target_link_libraries(flotilla_baseline PUBLIC flotilla_framework flotilla_models
                        PRIVATE flotilla_warnings)
endif()

# The benchmark program: diagram against baseline, and formations of N vessels. No test runs
# it; the sanitized build (scripts/test.sh --sanitize) leaves it out.
option(FLOTILLA_BUILD_BENCHMARK "Build flotilla_bench" ON)
file(GLOB FLOTILLA_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(FLOTILLA_BENCH_SOURCES AND FLOTILLA_BUILD_BENCHMARK)
  add_executable(flotilla_bench ${FLOTILLA_BENCH_SOURCES})
  flotilla_unity_build(flotilla_bench)
  target_link_libraries(flotilla_bench PRIVATE flotilla_program_allocator flotilla_blocks
                        flotilla_framework CLI11::CLI11 flotilla_warnings)
  target_include_directories(flotilla_bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(flotilla_bench PRIVATE
    FLOTILLA_BENCH_PLUGIN="$<TARGET_FILE:flotilla_test_plugin>")
  add_dependencies(flotilla_bench flotilla_test_plugin)
  foreach(optional_library flotilla_generators flotilla_baseline)
    if(TARGET ${optional_library})
      target_link_libraries(flotilla_bench PRIVATE ${optional_library})
    endif()
  endforeach()
endif()

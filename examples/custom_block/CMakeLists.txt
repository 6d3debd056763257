# A block of one's own, built outside Flotilla's source tree against an installed Flotilla
# (docs/extending.md walks through it):
#
#   cmake -S examples/custom_block -B build-ship -DCMAKE_PREFIX_PATH=<Flotilla's prefix>
#   cmake --build build-ship && ctest --test-dir build-ship
#   FLOTILLA_PLUGIN_PATH=build-ship flotilla run examples/custom_block/diagrams/heading_autopilot.json
cmake_minimum_required(VERSION 3.22)
project(ship_blocks LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Flotilla 0.2 REQUIRED)
find_package(GTest REQUIRED)

# The block's code, shared by the plugin and its unit test.
add_library(nomoto_ship OBJECT nomoto_ship.cpp)
set_target_properties(nomoto_ship PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(nomoto_ship PUBLIC Flotilla::engine)
target_compile_options(nomoto_ship PRIVATE -Wall -Wextra -Wpedantic)

# The plugin: a shared library that a diagram names in its "plugins" list.
add_library(ship_blocks MODULE ship_blocks_plugin.cpp)
target_link_libraries(ship_blocks PRIVATE nomoto_ship Flotilla::engine)
target_compile_options(ship_blocks PRIVATE -Wall -Wextra -Wpedantic)

# The block's unit test, with Flotilla's BlockHarness.
enable_testing()
add_executable(nomoto_ship_test nomoto_ship_test.cpp)
target_link_libraries(nomoto_ship_test PRIVATE nomoto_ship Flotilla::testing GTest::gtest_main)
target_compile_options(nomoto_ship_test PRIVATE -Wall -Wextra -Wpedantic)
add_test(NAME nomoto_ship_test COMMAND nomoto_ship_test)

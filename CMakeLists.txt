cmake_minimum_required(VERSION 3.22)
project(flotilla VERSION 0.2.0 LANGUAGES CXX)
# The plugin ABI (cmake/version.hpp.in): raised whenever Block, Context, BlockType or the
# plugin entry point change, so that a plugin built against another one is refused.
set(FLOTILLA_PLUGIN_ABI_VERSION 4)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The engine and the blocks are shared libraries, so that a plugin (a shared library of
# block types, framework/engine/plugin.hpp) registers into the same registry as the
# command line's; everything else is linked statically, position-independent.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(GNUInstallDirs)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLOTILLA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FLOTILLA_WERROR "Treat warnings as errors" OFF)
option(FLOTILLA_BUILD_PYTHON "Build the Python module flotilla (python/, docs/python.md)" ON)
option(FLOTILLA_BUILD_FUZZER "Build the libFuzzer target flotilla_fuzz_loader (Clang only)" OFF)

# The fuzzer (tests/fuzz/): every target is instrumented for coverage and ASan/UBSan, and
# UBSan findings abort so that libFuzzer reports them. Only with FLOTILLA_BUILD_FUZZER.
if(FLOTILLA_BUILD_FUZZER)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                        -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
  else()
    message(WARNING "FLOTILLA_BUILD_FUZZER needs Clang (configure with CXX=clang++): "
                    "flotilla_fuzz_loader is not built")
  endif()
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED CONFIG)

add_library(flotilla_warnings INTERFACE)
target_compile_options(flotilla_warnings INTERFACE -Wall -Wextra -Wpedantic)
# Calls inside a shared library bind to its own functions (and may be inlined), as in a
# static one: GCC otherwise assumes that any exported function may be interposed.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(flotilla_warnings INTERFACE -fno-semantic-interposition)
endif()
# GCC 12 reports false -Wrestrict positives inside libstdc++'s string concatenation at -O2
# (GCC bug 105329); the warning says nothing about our code there.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(flotilla_warnings INTERFACE -Wno-restrict)
endif()
if(FLOTILLA_WERROR)
  target_compile_options(flotilla_warnings INTERFACE -Werror)
endif()

# Unity builds of the libraries, programs and tests (16 sources per translation unit): their
# sources share heavy headers (Eigen, nlohmann json, the registry, GoogleTest), which a batch
# parses and instantiates once; a block's 28-line file otherwise takes 4 s, nearly all of it
# headers. Each test file keeps its file-local names in a namespace of its own
# (tests/CMakeLists.txt).
option(FLOTILLA_UNITY_BUILD "Build the libraries, programs and tests as unity builds" ON)
function(flotilla_unity_build)
  if(FLOTILLA_UNITY_BUILD)
    set_target_properties(${ARGN} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 16)
  endif()
endfunction()

# The framework in three layers, each its own library, dependencies pointing one way
# (studies -> io -> engine; docs/architecture.md). tests/layering/check_layers.cmake fails
# the build's test suite if a file includes a layer above its own.
#  engine:  blocks, the built System, the builder, registry, simulator and integrators.
file(GLOB FLOTILLA_ENGINE_SOURCES CONFIGURE_DEPENDS framework/engine/*.cpp)
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/generated/framework/engine/version.hpp
               @ONLY)
add_library(flotilla_engine SHARED ${FLOTILLA_ENGINE_SOURCES})
set_target_properties(flotilla_engine PROPERTIES EXPORT_NAME engine VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(flotilla_engine PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/flotilla>)
target_link_libraries(flotilla_engine
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
         SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
         SUNDIALS::sunlinsoldense_shared SUNDIALS::sunlinsolspgmr_shared
         SUNDIALS::sunlinsolklu_shared SUNDIALS::sunmatrixdense_shared
         SUNDIALS::sunmatrixsparse_shared SUNDIALS::sunnonlinsolfixedpoint_shared
  PRIVATE flotilla_warnings ${CMAKE_DL_LIBS})
#  io:      JSON diagrams (reading, parameters and expressions, the loader), CSV, run.json,
#           describe and graph.
file(GLOB FLOTILLA_IO_SOURCES CONFIGURE_DEPENDS framework/io/*.cpp)
add_library(flotilla_io STATIC ${FLOTILLA_IO_SOURCES})
target_link_libraries(flotilla_io PUBLIC flotilla_engine PRIVATE flotilla_warnings)
#  studies: a run into a directory with its metrics, comparisons, figures and sweeps.
file(GLOB FLOTILLA_STUDIES_SOURCES CONFIGURE_DEPENDS framework/studies/*.cpp)
# The report's scripts and styles (framework/studies/report_assets.hpp), embedded from
# report/: uPlot from report/node_modules, installed by scripts/setup.sh (npm ci).
set(FLOTILLA_UPLOT_DIR ${PROJECT_SOURCE_DIR}/report/node_modules/uplot/dist)
if(NOT EXISTS ${FLOTILLA_UPLOT_DIR}/uPlot.iife.min.js)
  message(FATAL_ERROR "uPlot is missing from report/node_modules (the report's plotting "
                      "library): run `bash scripts/setup.sh`, or `npm ci` in report/")
endif()
set(FLOTILLA_REPORT_ASSET_FILES ${FLOTILLA_UPLOT_DIR}/uPlot.iife.min.js
    ${FLOTILLA_UPLOT_DIR}/uPlot.min.css ${PROJECT_SOURCE_DIR}/report/src/report.js
    ${PROJECT_SOURCE_DIR}/report/src/report.css)
set(FLOTILLA_REPORT_ASSETS_CPP ${PROJECT_BINARY_DIR}/generated/report_assets.cpp)
add_custom_command(
  OUTPUT ${FLOTILLA_REPORT_ASSETS_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${FLOTILLA_REPORT_ASSETS_CPP}
          -DNAMES=uplot_script|uplot_style|page_script|page_style
          "-DFILES=$<JOIN:${FLOTILLA_REPORT_ASSET_FILES},|>"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${FLOTILLA_REPORT_ASSET_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding the report's scripts and styles" VERBATIM)
add_library(flotilla_studies STATIC ${FLOTILLA_STUDIES_SOURCES} ${FLOTILLA_REPORT_ASSETS_CPP})
target_link_libraries(flotilla_studies PUBLIC flotilla_io PRIVATE SUNDIALS::kinsol_shared
                      flotilla_warnings)
# All three, for the command line, the tests and the benchmark.
add_library(flotilla_framework INTERFACE)
target_link_libraries(flotilla_framework INTERFACE flotilla_studies)
flotilla_unity_build(flotilla_engine flotilla_io flotilla_studies)

# Physical models, independent of the engine.
file(GLOB FLOTILLA_MODEL_SOURCES CONFIGURE_DEPENDS models/*.cpp)
if(FLOTILLA_MODEL_SOURCES)
  add_library(flotilla_models STATIC ${FLOTILLA_MODEL_SOURCES})
  target_include_directories(flotilla_models PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(flotilla_models PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                        PRIVATE flotilla_warnings)
  flotilla_unity_build(flotilla_models)
endif()

# The built-in blocks: a shared library whose blocks register themselves when it is loaded
# (blocks/builtin_blocks.hpp keeps it linked).
file(GLOB_RECURSE FLOTILLA_BLOCK_SOURCES CONFIGURE_DEPENDS blocks/*.cpp)
add_library(flotilla_blocks SHARED ${FLOTILLA_BLOCK_SOURCES})
set_target_properties(flotilla_blocks PROPERTIES EXPORT_NAME blocks VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_link_libraries(flotilla_blocks PUBLIC flotilla_engine PRIVATE flotilla_warnings)
flotilla_unity_build(flotilla_blocks)
if(TARGET flotilla_models)
  target_link_libraries(flotilla_blocks PRIVATE flotilla_models)
endif()

# BlockHarness (framework/testing/): drives one block alone, for unit tests of a block.
file(GLOB FLOTILLA_TESTING_SOURCES CONFIGURE_DEPENDS framework/testing/*.cpp)
add_library(flotilla_testing SHARED ${FLOTILLA_TESTING_SOURCES})
set_target_properties(flotilla_testing PROPERTIES EXPORT_NAME testing VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_link_libraries(flotilla_testing PUBLIC flotilla_engine PRIVATE flotilla_warnings)
flotilla_unity_build(flotilla_testing)

# Diagram generators (formations of N vessels), used by the command line and the benchmark.
file(GLOB FLOTILLA_GENERATOR_SOURCES CONFIGURE_DEPENDS generators/*.cpp)
if(FLOTILLA_GENERATOR_SOURCES)
  add_library(flotilla_generators STATIC ${FLOTILLA_GENERATOR_SOURCES})
  target_link_libraries(flotilla_generators PUBLIC flotilla_engine PRIVATE flotilla_warnings)
  flotilla_unity_build(flotilla_generators)
endif()

# The programs' allocator (apps/allocator/program_allocator.hpp): mimalloc, from Debian's
# libmimalloc-dev, replaces the C library's malloc in the command line and the benchmark. Left
# out under a sanitizer, which brings an allocator of its own.
option(FLOTILLA_WITH_MIMALLOC "Link the command line and the benchmark with mimalloc" ON)
if(FLOTILLA_WITH_MIMALLOC AND (FLOTILLA_BUILD_FUZZER OR CMAKE_CXX_FLAGS MATCHES
                                "-fsanitize=[a-z,]*(address|thread|memory)"))
  message(STATUS "mimalloc left out: the sanitizer replaces malloc itself")
  set(FLOTILLA_WITH_MIMALLOC OFF)
endif()
add_library(flotilla_program_allocator STATIC apps/allocator/program_allocator.cpp)
target_include_directories(flotilla_program_allocator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flotilla_program_allocator PRIVATE flotilla_warnings)
if(FLOTILLA_WITH_MIMALLOC)
  find_package(mimalloc 2.0 CONFIG)
  if(NOT mimalloc_FOUND)
    message(FATAL_ERROR "mimalloc not found: install Debian's libmimalloc-dev (bash "
                        "scripts/setup.sh does), or configure with -DFLOTILLA_WITH_MIMALLOC=OFF")
  endif()
  target_link_libraries(flotilla_program_allocator PUBLIC mimalloc)
  target_compile_definitions(flotilla_program_allocator PRIVATE FLOTILLA_WITH_MIMALLOC)
endif()

# The command line.
file(GLOB FLOTILLA_APP_SOURCES CONFIGURE_DEPENDS apps/flotilla/*.cpp)
add_executable(flotilla ${FLOTILLA_APP_SOURCES})
flotilla_unity_build(flotilla)
# The allocator first: its malloc must come before the C library's.
target_link_libraries(flotilla PRIVATE flotilla_program_allocator flotilla_blocks
                      flotilla_framework CLI11::CLI11 flotilla_warnings)
if(TARGET flotilla_generators)
  target_link_libraries(flotilla PRIVATE flotilla_generators)
endif()
# MPI (Open MPI from Debian, scripts/setup.sh) shares a sweep's cases among the ranks of
# `mpirun -n K flotilla sweep ...`; without it, sweeps run in one process.
option(FLOTILLA_WITH_MPI "Build flotilla sweep with MPI when MPI is found" ON)
if(FLOTILLA_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    target_link_libraries(flotilla PRIVATE MPI::MPI_CXX)
    target_compile_definitions(flotilla PRIVATE FLOTILLA_HAVE_MPI)
  else()
    message(WARNING "MPI not found: flotilla sweep runs in one process only")
  endif()
endif()

# Plugins for the tests and the benchmark (a good one, and those the loader refuses).
add_subdirectory(tests/plugins)

# The hand-fused baseline of the five-vessel formation and the benchmark program (bench/).
add_subdirectory(bench)

# The Python module (python/): pybind11 over the same libraries.
if(FLOTILLA_BUILD_PYTHON)
  add_subdirectory(python)
endif()

include(cmake/install.cmake)

if(FLOTILLA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(FLOTILLA_BUILD_FUZZER AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  add_subdirectory(tests/fuzz)
endif()

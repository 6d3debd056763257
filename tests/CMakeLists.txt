find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE FLOTILLA_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
file(GLOB FLOTILLA_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_executable(flotilla_tests ${FLOTILLA_TEST_SOURCES} ${FLOTILLA_TEST_SUPPORT})
# A unity build, as the libraries' (16 test files per translation unit): each test file keeps
# its file-local names in a namespace of its own, named after the file (tests/blocks/
# relay_test.cpp: flotilla::relay_test), so that the files batched together do not clash.
flotilla_unity_build(flotilla_tests)
target_link_libraries(flotilla_tests PRIVATE flotilla_blocks flotilla_testing flotilla_framework
                      GTest::gtest_main flotilla_warnings)
target_include_directories(flotilla_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(flotilla_tests PRIVATE
  FLOTILLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FLOTILLA_BINARY="$<TARGET_FILE:flotilla>")
foreach(optional_library flotilla_generators flotilla_baseline)
  if(TARGET ${optional_library})
    target_link_libraries(flotilla_tests PRIVATE ${optional_library})
  endif()
endforeach()
# The test plugins (tests/plugins/CMakeLists.txt), by their folder.
target_compile_definitions(flotilla_tests PRIVATE
  FLOTILLA_TEST_PLUGIN_DIR="$<TARGET_FILE_DIR:flotilla_test_plugin>")
add_dependencies(flotilla_tests flotilla flotilla_test_plugin flotilla_test_plugin_other_abi
                 flotilla_test_plugin_clash_builtin flotilla_test_plugin_clash_plugin
                 flotilla_test_plugin_throws flotilla_test_plugin_static flotilla_test_not_a_plugin)
# A sanitized build (scripts/test.sh --sanitize) instruments the code under test (the
# libraries, the command line, the plugins) with AddressSanitizer and
# UndefinedBehaviorSanitizer, and the tests' own code with AddressSanitizer only. The test
# files were 55% of the sanitized build's compile time (1097 of 1979 CPU seconds), and
# UndefinedBehaviorSanitizer's checks of their expanded test macros about 45% of each
# (tests/blocks/catalog_test.cpp: 39 s with both, 22 s with AddressSanitizer alone).
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*undefined")
  target_compile_options(flotilla_tests PRIVATE -fno-sanitize=undefined)
endif()
# The tests' own code at -O1 in a Release build: it compiles in two thirds of the time of
# -O3 (tests/blocks/catalog_test.cpp: 23 s against 36 s), and the tests were half of a
# build's compile time; the code under test (the libraries, the command line) keeps -O3.
target_compile_options(flotilla_tests PRIVATE $<$<CONFIG:Release>:-O1>)
gtest_discover_tests(flotilla_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The programs' allocator, in a test program linked as the command line is (the allocator
# first): flotilla_tests itself runs on the C library's malloc.
add_executable(flotilla_allocator_tests allocator/program_allocator_check.cpp)
target_link_libraries(flotilla_allocator_tests PRIVATE flotilla_program_allocator
                      GTest::gtest_main flotilla_warnings)
target_compile_definitions(flotilla_allocator_tests PRIVATE FLOTILLA_BINARY="$<TARGET_FILE:flotilla>")
if(FLOTILLA_WITH_MIMALLOC)
  target_compile_definitions(flotilla_allocator_tests PRIVATE FLOTILLA_WITH_MIMALLOC)
endif()
add_dependencies(flotilla_allocator_tests flotilla)
gtest_discover_tests(flotilla_allocator_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# The diagram schema: every diagrams/**/*.json validates against schema/diagram.schema.json,
# wrong documents are rejected, and its block types and parameters match `flotilla blocks`.
# Debian's python3 (with python3-jsonschema, from scripts/setup.sh), not a python3 found first
# on PATH (e.g. a pyenv build without jsonschema).
find_program(FLOTILLA_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FLOTILLA_SYSTEM_PYTHON)
  message(WARNING "/usr/bin/python3 not found: the test schema.validates_every_diagram will fail "
                  "(scripts/setup.sh installs python3-jsonschema)")
endif()
add_test(NAME schema.validates_every_diagram
         COMMAND ${FLOTILLA_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/schema/validate_diagrams.py
                 ${PROJECT_SOURCE_DIR} $<TARGET_FILE:flotilla>)
set_tests_properties(schema.validates_every_diagram PROPERTIES TIMEOUT 120)

# The report in a real browser (tests/report/browser_test.mjs): Debian's Chromium, driven by
# puppeteer-core from report/node_modules (both from scripts/setup.sh), opens the reports
# of a run, a compare, a sweep and the formation from file URLs.
find_program(FLOTILLA_NODE node)
if(NOT FLOTILLA_NODE)
  message(WARNING "node not found: the test report.in_headless_chromium will fail "
                  "(scripts/setup.sh installs nodejs)")
endif()
add_test(NAME report.in_headless_chromium
         COMMAND ${FLOTILLA_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/report/browser_test.mjs
                 $<TARGET_FILE:flotilla>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(report.in_headless_chromium PROPERTIES TIMEOUT 300)

# Style: every C++ file as clang-format (the repository's .clang-format) leaves it.
find_program(FLOTILLA_CLANG_FORMAT clang-format)
if(FLOTILLA_CLANG_FORMAT)
  file(GLOB_RECURSE FLOTILLA_FORMATTED_SOURCES CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/framework/*.cpp ${PROJECT_SOURCE_DIR}/framework/*.hpp
       ${PROJECT_SOURCE_DIR}/blocks/*.cpp ${PROJECT_SOURCE_DIR}/blocks/*.hpp
       ${PROJECT_SOURCE_DIR}/models/*.cpp ${PROJECT_SOURCE_DIR}/models/*.hpp
       ${PROJECT_SOURCE_DIR}/apps/*.cpp ${PROJECT_SOURCE_DIR}/apps/*.hpp
       ${PROJECT_SOURCE_DIR}/generators/*.cpp ${PROJECT_SOURCE_DIR}/generators/*.hpp
       ${PROJECT_SOURCE_DIR}/bench/*.cpp ${PROJECT_SOURCE_DIR}/bench/*.hpp
       ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.hpp
       ${PROJECT_SOURCE_DIR}/examples/*.cpp ${PROJECT_SOURCE_DIR}/examples/*.hpp
       ${PROJECT_SOURCE_DIR}/python/*.cpp ${PROJECT_SOURCE_DIR}/python/*.hpp)
  add_test(NAME style.clang_format
           COMMAND ${FLOTILLA_CLANG_FORMAT} --dry-run --Werror ${FLOTILLA_FORMATTED_SOURCES})
endif()

# The framework's layers (engine <- io <- studies) and the blocks' dependence on the engine
# alone: an include against them fails this test.
add_test(NAME layering.includes_point_one_way
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.cmake)
# Small files with one purpose: no file in framework/ or generators/ over 450 lines, no
# function there over 80.
add_test(NAME layering.file_and_function_sizes
         COMMAND ${FLOTILLA_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_sizes.py
                 ${PROJECT_SOURCE_DIR} framework generators)

# The installed package: `cmake --install` into a temporary prefix, examples/custom_block
# built against it (find_package(Flotilla)), its unit test and its diagram (a plugin)
# run with the installed flotilla and checked against the closed form.
add_test(NAME install.custom_block_example
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/custom_block_example.sh
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} "${CMAKE_CXX_FLAGS}"
                 "${CMAKE_EXE_LINKER_FLAGS}")
set_tests_properties(install.custom_block_example PROPERTIES TIMEOUT 900)

# The Python API (python/, docs/python.md): pytest, one ctest test per file, against the
# module in build/python and the command line of this build. Under AddressSanitizer the
# interpreter (not instrumented) preloads the sanitizers' runtimes; Python's own
# allocations at exit are no leaks of ours.
if(FLOTILLA_BUILD_PYTHON)
  set(flotilla_python_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
      "FLOTILLA_EXECUTABLE=$<TARGET_FILE:flotilla>" "MPLBACKEND=Agg" "PYTHONDONTWRITEBYTECODE=1")
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                    OUTPUT_VARIABLE flotilla_libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so
                    OUTPUT_VARIABLE flotilla_libubsan OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND flotilla_python_env "LD_PRELOAD=${flotilla_libasan}:${flotilla_libubsan}"
         "ASAN_OPTIONS=detect_leaks=0")
  endif()
  file(GLOB flotilla_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test_file ${flotilla_python_tests})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python.${test_name}
             COMMAND ${FLOTILLA_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python.${test_name} PROPERTIES ENVIRONMENT "${flotilla_python_env}"
                         TIMEOUT 900)
  endforeach()
endif()

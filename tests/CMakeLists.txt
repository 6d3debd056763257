find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE FLOTILLA_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
file(GLOB FLOTILLA_TEST_SUPPORT CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/framework/testing/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_executable(flotilla_tests ${FLOTILLA_TEST_SOURCES} ${FLOTILLA_TEST_SUPPORT})
target_link_libraries(flotilla_tests PRIVATE flotilla_blocks flotilla_framework GTest::gtest_main
                      flotilla_warnings)
target_include_directories(flotilla_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(flotilla_tests PRIVATE
  FLOTILLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FLOTILLA_BINARY="$<TARGET_FILE:flotilla>")
add_dependencies(flotilla_tests flotilla)
gtest_discover_tests(flotilla_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

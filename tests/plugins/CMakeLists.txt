# Plugins for the tests (tests/plugins/plugin_test.cpp) and the benchmark
# (bench/plugin_comparison.cpp): test_plugin.cpp built with definitions that make a good
# plugin or one the loader refuses.
function(flotilla_test_plugin target)
  add_library(${target} MODULE ${CMAKE_CURRENT_SOURCE_DIR}/test_plugin.cpp)
  target_link_libraries(${target} PRIVATE flotilla_engine flotilla_warnings)
  target_compile_definitions(${target} PRIVATE ${ARGN})
endfunction()

# A good one: the lag as "PluginLag".
flotilla_test_plugin(flotilla_test_plugin FLOTILLA_TEST_PLUGIN_TYPE="PluginLag")
# Built against another plugin ABI (the version constant changed): refused.
math(EXPR flotilla_other_abi "${FLOTILLA_PLUGIN_ABI_VERSION} + 1")
flotilla_test_plugin(flotilla_test_plugin_other_abi FLOTILLA_TEST_PLUGIN_TYPE="PluginLag"
                     FLOTILLA_PLUGIN_ABI_VERSION=${flotilla_other_abi})
# A type named as a built-in one, and as the good plugin's: refused.
flotilla_test_plugin(flotilla_test_plugin_clash_builtin FLOTILLA_TEST_PLUGIN_TYPE="Gain")
flotilla_test_plugin(flotilla_test_plugin_clash_plugin FLOTILLA_TEST_PLUGIN_TYPE="PluginLag")
# An entry point that throws: refused.
flotilla_test_plugin(flotilla_test_plugin_throws FLOTILLA_TEST_PLUGIN_THROWS)
# Registering statically (FLOTILLA_REGISTER_BLOCK) inside a plugin: accepted.
flotilla_test_plugin(flotilla_test_plugin_static FLOTILLA_TEST_PLUGIN_STATIC)
# No plugin at all.
add_library(flotilla_test_not_a_plugin MODULE ${CMAKE_CURRENT_SOURCE_DIR}/not_a_plugin.cpp)

// The test plugins (tests/plugins/CMakeLists.txt builds this file several times): the lag
// of first_order_lag.hpp registered as FLOTILLA_TEST_PLUGIN_TYPE, or, by the definitions
// of each target, a plugin the loader must refuse.
#include <stdexcept>

#include "framework/engine/plugin.hpp"
#include "tests/plugins/first_order_lag.hpp"

#if defined(FLOTILLA_TEST_PLUGIN_STATIC)
// A plugin may also register statically, as the built-in blocks do.
FLOTILLA_REGISTER_BLOCK(static_lag,
                        (::flotilla::test_plugin::first_order_lag_type("PluginStaticLag")))
#endif

FLOTILLA_PLUGIN(registrar) {
#if defined(FLOTILLA_TEST_PLUGIN_THROWS)
  (void)registrar;
  throw std::runtime_error("the test plugin refuses to register");
#elif defined(FLOTILLA_TEST_PLUGIN_TYPE)
  registrar.add(flotilla::test_plugin::first_order_lag_type(FLOTILLA_TEST_PLUGIN_TYPE));
#else
  (void)registrar;
#endif
}

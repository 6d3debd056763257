// A shared library that is no Flotilla plugin: it exports no FLOTILLA_PLUGIN functions.
extern "C" int flotilla_test_not_a_plugin() {
  return 42;
}

// A shared library that is not a tvsolve plugin: no TVSOLVE_PLUGIN.
extern "C" int tvsolve_test_not_a_plugin() { return 1; }

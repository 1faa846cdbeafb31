// ori-test-noentry.so: a valid shared library that is not an OriStudio plugin (no entry points,
// built with add_library instead of oristudio_add_plugin).
extern "C" int test_noentry_something() { return 42; }

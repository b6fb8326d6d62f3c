// A shared library that exports something, but not the plugin entry symbol.
extern "C" __attribute__((visibility("default"))) int stuntman_not_the_entry(void) { return 42; }

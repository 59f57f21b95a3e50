// A shared library without the registration symbol (no TRAJBENCH_PLUGIN).
extern "C" __attribute__((visibility("default"))) int not_a_plugin() { return 1; }

// stuntman-view: the viewer on its own (the same as `stuntman view`), for tests and scripts.
#include "stuntman/viewer/viewer.hpp"

int main(int argc, char** argv) { return stuntman::viewer::viewCommand({argv + 1, argv + argc}); }

// A file of draw/ that includes a header of lesson/, the layer above it: the build
// rejects it (tests/layers.cmake), since draw/'s include roots hold no lesson/.
#include "lesson/cli.hpp"

int homogen_layers_up() { return 0; }

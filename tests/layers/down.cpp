// A file of draw/ that includes the layers below it: it compiles (tests/layers.cmake).
#include "base/text.hpp"
#include "gl/backend.hpp"
#include "io/json.hpp"
#include "math/slides.hpp"

int homogen_layers_down() { return 0; }

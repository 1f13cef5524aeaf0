// A source that includes a Belos header: the layer include check must reject it in any layer
// that does not link the solver group (test/headers/CMakeLists.txt, layer_include_check_*).
#include <BelosTypes.hpp>

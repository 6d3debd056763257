#include "blocks/builtin_blocks.hpp"

namespace flotilla {

void link_builtin_blocks() {}

}  // namespace flotilla

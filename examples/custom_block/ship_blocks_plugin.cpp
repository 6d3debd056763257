// The plugin's one entry point: the block types it adds to Flotilla.
#include "framework/engine/plugin.hpp"
#include "nomoto_ship.hpp"

FLOTILLA_PLUGIN(registrar) {
  registrar.add(ship::nomoto_ship_type());
}

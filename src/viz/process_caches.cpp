#include "viscon/viz/process_caches.h"

#include <cairo.h>
#include <fontconfig/fontconfig.h>

namespace viscon {

void releaseDrawingCaches() {
  cairo_debug_reset_static_data();
  FcFini();
}

}  // namespace viscon

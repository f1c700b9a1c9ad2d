#pragma once
/// Loading the image I/O module (src/image_io/module.h): found beside the program (the
/// build tree) or in the library folder of an installed tree, and accepted only if it was
/// made by this build.
#include "../image_io/module.h"

namespace sr::image_io {

/// Starts loading the module on a thread of its own (a no-op once started).
void preload();
/// The module's table, loading it now if need be; throws RuntimeFailure if it cannot be loaded.
const sr_image_io_table_v1& table();

}  // namespace sr::image_io

#pragma once
/// From the object library (file layer) to the render-ready scene: every placed copy of
/// the root object instanced into world space.
#include "sr/file/library.h"
#include "sr/geometry/placed_scene.h"
#include "sr/geometry/scene.h"

namespace sr {

/// Instances the library's root object into a flat scene. Throws InputError (at the root
/// object's `define`) when the result would exceed the limits, before allocating it.
Scene flatten(const ObjectLibrary& library);
/// The same from the placed scene.
Scene flatten(const PlacedScene& placed);

}  // namespace sr

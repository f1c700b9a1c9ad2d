#pragma once
/// From the object library (file layer) to the render-ready scene: every placed copy of
/// the root object instanced into world space.
#include "sr/file/library.h"
#include "sr/geometry/placed_scene.h"
#include "sr/geometry/scene.h"
#include "sr/geometry/vertex_normals.h"

namespace sr {

/// Instances the library's root object into a flat scene. Throws InputError (at the root
/// object's `define`) when the result would exceed the limits, before allocating it. With a
/// crease angle, the scene also has a normal per corner (Scene::corner_normals).
Scene flatten(const ObjectLibrary& library, const Crease& crease = {});
/// The same from the placed scene.
Scene flatten(const PlacedScene& placed, const Crease& crease = {});

}  // namespace sr

#pragma once
/// Reading the objects of a scene: an object file of the paper's format or, recognised by
/// content, a mesh file read as one object.
#include <string>

#include "sr/file/library.h"

namespace sr {

/// Reads an object file, or (recognised by content) a mesh file as one object.
ObjectLibrary read_objects(const std::string& path, const Limits& limits);

}  // namespace sr

#pragma once
/// Reading the objects of a scene: an object file of the paper's format or, recognised by
/// content, a mesh file read as one object.
#include <string>

#include "sr/file/builder.h"
#include "sr/file/input.h"
#include "sr/file/library.h"

namespace sr {

/// Reads the object file at `path` ("-": standard input) into `builder`, once: an object
/// file of the paper's format (and what it includes) or, recognised by content, a mesh file
/// as one object named after the file. Each file holds at most `max_file_bytes`. A
/// Wavefront OBJ is read on `threads` (the same mesh on any number).
void read_objects(const std::string& path, ObjectBuilder& builder, std::uint64_t max_file_bytes, int threads = 1);
/// The same for an input already read.
void read_objects(const InputFile& in, ObjectBuilder& builder, std::uint64_t max_file_bytes);
/// The same into a new library with `limits`.
ObjectLibrary read_objects(const std::string& path, const Limits& limits, int threads = 1);

}  // namespace sr

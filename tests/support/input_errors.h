#pragma once
/// The headline (`FILE:LINE:COL: error: WHAT`) of the error an input provokes, for tests
/// that assert the exact message.
#include <string>

#include "sr/util/limits.h"

namespace srtest {

/// The headline of the InputError that parsing + flattening `text` (named test.obj) throws,
/// or "no error" when it parses.
std::string object_error(const std::string& text, sr::Limits limits = {});

/// The same for an object file on disk.
std::string object_file_error(const std::string& path, sr::Limits limits = {});

/// The headline of the InputError that reading `path` as the renderers read their object
/// input throws (sr::read_objects: the paper's format or a mesh, told by content), or
/// "no error".
std::string object_input_error(const std::string& path, int threads = 1);

/// The headline of the InputError that parsing `text` as a user file (user.txt) throws, or
/// "no error".
std::string user_error(const std::string& text);

}  // namespace srtest

#pragma once
/// The object-file grammar (docs/scene-format.md). The parser reads tokens and drives an ObjectBuilder;
/// it knows nothing of how objects are stored.
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "sr/file/builder.h"
#include "sr/file/input.h"
#include "sr/util/limits.h"

namespace sr {

/// Parses the object file at `path` ("-": standard input; and the files it includes, each
/// at most `max_file_bytes`) into `builder`.
void parse_object_file(const std::string& path, ObjectBuilder& builder,
                       std::uint64_t max_file_bytes = Limits{}.max_file_bytes);
/// Parses an object file already read (its includes are read from its folder).
void parse_object_input(const InputFile& in, ObjectBuilder& builder,
                        std::uint64_t max_file_bytes = Limits{}.max_file_bytes);
/// Parses object-file text; `file_name` names it in messages, includes resolve from the
/// current folder.
void parse_object_text(std::string_view text, const std::string& file_name, ObjectBuilder& builder);

/// A colour name of docs/scene-format.md or `#RRGGBB`, components 0..1; false if it is neither.
bool parse_color(std::string_view word, glm::vec3& out);
/// " (did you mean 'red'?)" for a word near a colour name (a slip, or the name in capitals),
/// or "".
std::string color_hint(std::string_view word);

/// Whether `s` is an object name: `[A-Za-z_][A-Za-z0-9_.-]*`.
bool is_object_name(std::string_view s);


}  // namespace sr

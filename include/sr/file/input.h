#pragma once
/// Reading an input file: once, in one pass, from a file, a pipe, a FIFO or (for "-")
/// standard input, so that an input that cannot be read twice works like any other. The
/// bytes are checked as they arrive: a text input stops at the first byte its formats
/// forbid, and every input at a size limit, each with an error located in the file.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "sr/util/error.h"

namespace sr {

/// What a file is, for recognising one that is read twice (an include cycle through a hard
/// link or a symbolic link is the same file): its device and inode.
struct FileId {
    std::uint64_t device = 0, inode = 0;
    bool operator==(const FileId&) const = default;
};

/// How an input's bytes are checked as they are read.
enum class Content {
    Text,    ///< a control byte other than tab, LF, CR, FF and VT is an error at its position
    Binary,  ///< any byte
    /// Binary STL: an 84-byte header, then 50-byte facets; a facet with a vertex coordinate
    /// that is not a finite number is an error, found as its bytes arrive (so a stream of
    /// random bytes that happens to look like STL ends within its first facets).
    BinaryStl,
};

/// How to read the rest of an input, decided from its first bytes.
struct Reading {
    Content content = Content::Text;
    /// Stop after this many bytes: a format that announces its own length (binary STL), so
    /// that an endless input of that shape ends there.
    std::uint64_t length = UINT64_MAX;
};

struct InputFile {
    std::string name;    ///< the name messages use: the path as given, or "<stdin>" for "-"
    std::string folder;  ///< where names in it are found: the file's folder ("" for the current one)
    std::string_view bytes;  ///< everything it holds (in `storage`)
    FileId id;
    bool regular = false;  ///< a regular file (not a pipe, FIFO, terminal or device)
    /// What holds `bytes`, shared by copies: the bytes read.
    std::shared_ptr<const void> storage;
};

/// Where a file was named (an `include` statement): a file that cannot be opened is
/// reported there, as "ROLE 'NAME' not found" or "cannot open ROLE 'NAME': REASON".
struct NamedAt {
    FileLoc loc;
    std::string role;  ///< e.g. "included file"
};

/// The name under which "-" (standard input) appears in messages.
inline constexpr const char* kStdinName = "<stdin>";

/// Reads `path` ("-": standard input) whole. `decide` is told the first bytes (up to 64 KiB,
/// fewer only at the end of the input) and whether the input is a regular file, and says
/// how all its bytes are read. Throws InputError at the offending byte, or at 1:1 for an
/// input that cannot be opened (at `named_at` if given) or read, or holds more than `max_bytes`.
InputFile read_input(const std::string& path, std::uint64_t max_bytes,
                     const std::function<Reading(std::string_view head, bool regular)>& decide,
                     const NamedAt* named_at = nullptr);

/// The same for an input that is text whatever it holds.
InputFile read_text_input(const std::string& path, std::uint64_t max_bytes, const NamedAt* named_at = nullptr);

/// Where in `text` byte `offset` stands: line and column from 1 (a UTF-8 byte-order mark
/// at the start does not count in the first line's columns).
FileLoc locate(std::string_view text, std::size_t offset, const std::string& file);

/// The first control byte of `text` other than tab, LF, CR, FF and VT, at or after `from`;
/// npos if none.
std::size_t find_control_byte(std::string_view text, std::size_t from = 0);

}  // namespace sr

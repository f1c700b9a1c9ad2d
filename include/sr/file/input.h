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

/// A text input taken as it arrives, whole lines at a time, instead of kept whole: a large
/// mesh is never in memory as text, only one buffer of its lines (reused, so no page of it
/// is touched for the first time after the first few).
class LineSink {
public:
    virtual ~LineSink() = default;
    /// Called once, before any lines, for a regular file of `size` bytes: `sample(offset, n)`
    /// reads up to n of its bytes from `offset` on, apart from the stream (for an estimate
    /// of what the file holds).
    virtual void plan(std::uint64_t size, const std::function<std::string(std::uint64_t offset, std::size_t n)>& sample) {
        (void)size;
        (void)sample;
    }
    /// The next lines, the first of them line `first_line` of the input: whole lines, but for
    /// the input's last, which may lack its line end.
    virtual void take(std::string_view lines, int first_line) = 0;
};

/// How to read the rest of an input, decided from its first bytes.
struct Reading {
    Content content = Content::Text;
    /// Stop after this many bytes: a format that announces its own length (binary STL), so
    /// that an endless input of that shape ends there.
    std::uint64_t length = UINT64_MAX;
    /// For text: where its lines go as they arrive (checked first, as any text's bytes are);
    /// the InputFile's `bytes` then hold only its first bytes, the ones decided from.
    LineSink* sink = nullptr;
};

struct InputFile {
    std::string name;    ///< the name messages use: the path as given, or "<stdin>" for "-"
    std::string folder;  ///< where names in it are found: the file's folder ("" for the current one)
    std::string_view bytes;  ///< everything it holds (in `storage`); read into a LineSink, its first bytes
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

/// The name messages give the input at `path` (InputFile::name) and the folder names in it
/// are found in (InputFile::folder).
std::string input_name(const std::string& path);
std::string input_folder(const std::string& path);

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
/// at the start does not count in the first line's columns). `first_line`: the line `text`
/// starts on, for a part of an input (a byte-order mark counts only at line 1).
FileLoc locate(std::string_view text, std::size_t offset, const std::string& file, int first_line = 1);

/// The first control byte of `text` other than tab, LF, CR, FF and VT, at or after `from`;
/// npos if none.
std::size_t find_control_byte(std::string_view text, std::size_t from = 0);

/// The line ends ('\n') in `text`.
std::size_t count_line_ends(std::string_view text);

}  // namespace sr

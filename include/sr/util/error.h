#pragma once
/// Source locations and the one error type the library throws.
#include <stdexcept>
#include <string>
#include <string_view>

namespace sr {

/// A line and column in a text, from 1 (columns in bytes).
struct TextPos {
    int line = 1;
    int column = 1;
};

/// A position in an input file; lines and columns count from 1, columns in bytes.
struct FileLoc {
    std::string file;  ///< the file's name as given (or "<string>")
    int line = 1;      ///< line number, from 1
    int column = 1;    ///< byte column, from 1
};

/// Bad input: carries where it was found. Formats as `FILE:LINE:COL: error: WHAT`.
class InputError : public std::runtime_error {
public:
    /// `source_line`: the offending line, of which at most kEchoBytes around the column are kept.
    InputError(FileLoc loc, const std::string& what, std::string_view source_line = {});
    const FileLoc& loc() const { return loc_; }
    /// The bare message, without the location.
    const std::string& message() const { return message_; }
    /// The offending source line, or the part of it around the column (empty when unknown).
    const std::string& source_line() const { return source_line_; }
    /// The most bytes of a source line an error keeps and shows.
    static constexpr std::size_t kEchoBytes = 200;
    /// The full first line: `FILE:LINE:COL: error: WHAT`.
    std::string headline() const;
    /// The same error (place, source line) with another message.
    InputError reworded(const std::string& what) const;
    /// The headline, then (when known) the offending source line and a caret under the column.
    std::string report() const;

private:
    FileLoc loc_;
    std::string message_;
    std::string source_line_;
    int caret_ = 0;  ///< where the caret goes under source_line_
};

/// A failure that is not the user's input (unwritable output, out of memory): exit status 1.
class RuntimeFailure : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace sr

#include "sr/util/error.h"

#include <algorithm>

namespace sr {

static std::string headline_of(const FileLoc& loc, const std::string& what) {
    std::string s = loc.file;
    s.append(":").append(std::to_string(loc.line)).append(":").append(std::to_string(loc.column));
    s.append(": error: ").append(what);
    return s;
}

InputError::InputError(FileLoc loc, const std::string& what, std::string_view source_line)
    : std::runtime_error(headline_of(loc, what)), loc_(std::move(loc)), message_(what) {
    // At most kEchoBytes of the line, around the column: a 200 MB one-line file must not
    // echo 200 MB. Control bytes show as '?' so that the echo cannot upset a terminal.
    const std::size_t at = loc_.column > 0 ? static_cast<std::size_t>(loc_.column - 1) : 0;
    std::size_t from = 0, to = source_line.size();
    if (to > kEchoBytes) {
        from = at > kEchoBytes / 2 ? std::min(at - kEchoBytes / 2, to - std::min(to, kEchoBytes)) : 0;
        to = std::min(to, from + kEchoBytes);
    }
    if (from > 0) source_line_ = "...";
    caret_ = static_cast<int>(source_line_.size() + (at >= from ? at - from : 0));
    for (char c : source_line.substr(from, to - from))
        source_line_.push_back(static_cast<unsigned char>(c) < 0x20 && c != '\t' ? '?' : c);
    if (to < source_line.size()) source_line_ += "...";
}

InputError InputError::reworded(const std::string& what) const {
    InputError e(loc_, what);
    e.source_line_ = source_line_;
    e.caret_ = caret_;
    return e;
}

std::string InputError::headline() const { return headline_of(loc_, message_); }

std::string InputError::report() const {
    std::string out = headline();
    if (!source_line_.empty()) {
        out.append("\n  ").append(source_line_).append("\n  ");
        // Keep tabs so the caret lines up under the offending byte.
        for (int i = 0; i < caret_ && i < static_cast<int>(source_line_.size()); ++i)
            out.push_back(source_line_[i] == '\t' ? '\t' : ' ');
        out.push_back('^');
    }
    return out;
}

}  // namespace sr

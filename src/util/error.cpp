#include "sr/util/error.h"

#include <algorithm>

namespace sr {

/// The bytes of a UTF-8 sequence starting at s[i] (2 to 4, its continuation bytes and its
/// value checked: no overlong form, no surrogate, nothing above U+10FFFF), or 0.
static std::size_t utf8_length(std::string_view s, std::size_t i) {
    const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned lead = b(i);
    const std::size_t n = lead >= 0xC2 && lead <= 0xDF ? 2 : lead >= 0xE0 && lead <= 0xEF ? 3 : lead >= 0xF0 && lead <= 0xF4 ? 4 : 0;
    if (n == 0 || i + n > s.size()) return 0;
    for (std::size_t k = 1; k < n; ++k)
        if ((b(i + k) & 0xC0) != 0x80) return 0;
    if ((lead == 0xE0 && b(i + 1) < 0xA0) || (lead == 0xED && b(i + 1) >= 0xA0) || (lead == 0xF0 && b(i + 1) < 0x90) ||
        (lead == 0xF4 && b(i + 1) >= 0x90))
        return 0;
    return n;
}

static std::string headline_of(const FileLoc& loc, const std::string& what) {
    std::string s = loc.file;
    s.append(":").append(std::to_string(loc.line)).append(":").append(std::to_string(loc.column));
    s.append(": error: ").append(what);
    return s;
}

InputError::InputError(FileLoc loc, const std::string& what, std::string_view source_line)
    : std::runtime_error(headline_of(loc, what)), loc_(std::move(loc)), message_(what) {
    // At most kEchoBytes of the line, around the column: a 200 MB one-line file must not
    // echo 200 MB. Control bytes, DEL and bytes that are not UTF-8 (a binary file's) show as
    // '?', one for one, so that the echo cannot upset a terminal and the caret stays put.
    const std::size_t at = loc_.column > 0 ? static_cast<std::size_t>(loc_.column - 1) : 0;
    std::size_t from = 0, to = source_line.size();
    if (to > kEchoBytes) {
        from = at > kEchoBytes / 2 ? std::min(at - kEchoBytes / 2, to - std::min(to, kEchoBytes)) : 0;
        to = std::min(to, from + kEchoBytes);
    }
    if (from > 0) source_line_ = "...";
    caret_ = static_cast<int>(source_line_.size() + (at >= from ? at - from : 0));
    const std::string_view shown = source_line.substr(from, to - from);
    for (std::size_t i = 0; i < shown.size();) {
        const auto c = static_cast<unsigned char>(shown[i]);
        if (c >= 0x80) {
            const std::size_t n = utf8_length(shown, i);
            // C1 controls (U+0080..U+009F; U+009B is a terminal's CSI): '?' a byte, as C0's.
            const bool c1 = n == 2 && c == 0xC2 && static_cast<unsigned char>(shown[i + 1]) < 0xA0;
            if (n > 0 && !c1) source_line_.append(shown.substr(i, n));
            else source_line_.append(c1 ? 2 : 1, '?');
            i += n > 0 ? n : 1;
            continue;
        }
        source_line_.push_back((c < 0x20 && c != '\t') || c == 0x7F ? '?' : static_cast<char>(c));
        ++i;
    }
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
        // Keep tabs so the caret lines up under the offending byte; a character of several
        // bytes (every byte >= 0x80 left in the echo is UTF-8) takes one column.
        for (int i = 0; i < caret_ && i < static_cast<int>(source_line_.size()); ++i) {
            const auto c = static_cast<unsigned char>(source_line_[i]);
            if ((c & 0xC0) == 0x80) continue;
            out.push_back(c == '\t' ? '\t' : ' ');
        }
        out.push_back('^');
    }
    return out;
}

}  // namespace sr

#include "sr/util/error.h"

namespace sr {

static std::string headline_of(const FileLoc& loc, const std::string& what) {
    std::string s = loc.file;
    s.append(":").append(std::to_string(loc.line)).append(":").append(std::to_string(loc.column));
    s.append(": error: ").append(what);
    return s;
}

InputError::InputError(FileLoc loc, const std::string& what, std::string source_line)
    : std::runtime_error(headline_of(loc, what)),
      loc_(std::move(loc)),
      message_(what),
      source_line_(std::move(source_line)) {}

std::string InputError::headline() const { return headline_of(loc_, message_); }

std::string InputError::report() const {
    std::string out = headline();
    if (!source_line_.empty()) {
        out.append("\n  ").append(source_line_).append("\n  ");
        // Keep tabs so the caret lines up under the offending byte.
        for (int i = 1; i < loc_.column && i <= static_cast<int>(source_line_.size()); ++i)
            out.push_back(source_line_[i - 1] == '\t' ? '\t' : ' ');
        out.push_back('^');
    }
    return out;
}

}  // namespace sr

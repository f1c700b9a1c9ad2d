#pragma once
// Text output for the scene converters (scene2pov, scene2obj): a buffered writer with fast
// number formatting (a 1M-polygon scene is ~70 MB of text), and the one way they write it —
// to stdout, or to a file whole or not at all.
#include <charconv>
#include <cstdint>
#include <iostream>
#include <sstream>
#include <string>

#include <glm/vec3.hpp>

#include "sr/util/atomic_file.h"
#include "sr/util/error.h"

namespace sr::tools {

/// A buffered writer of text with fast number formatting (a 1M-polygon scene is ~70 MB).
class Out {
public:
    explicit Out(std::ostream& os) : os_(os) { buf_.reserve(1 << 20); }
    ~Out() { flush(); }
    Out& operator<<(const std::string& s) { buf_ += s; return spill(); }
    Out& operator<<(const char* s) { buf_ += s; return spill(); }
    Out& operator<<(char c) { buf_ += c; return spill(); }
    Out& operator<<(std::uint64_t v) { return number(v); }
    Out& operator<<(std::uint32_t v) { return number(v); }
    Out& operator<<(int v) { return number(v); }
    /// A double in the shortest form that reads back to `digits` significant digits.
    Out& real(double v, int digits = 17) {
        char tmp[40];
        auto r = std::to_chars(tmp, tmp + sizeof tmp, v, std::chars_format::general, digits);
        buf_.append(tmp, r.ptr);
        return spill();
    }
    Out& vec(const glm::dvec3& v, int digits = 17) {
        buf_ += '<';
        real(v.x, digits);
        buf_ += ',';
        real(v.y, digits);
        buf_ += ',';
        real(v.z, digits);
        buf_ += '>';
        return spill();
    }
    void flush() {
        os_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
        buf_.clear();
    }

private:
    template <class T>
    Out& number(T v) {
        char tmp[24];
        auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
        buf_.append(tmp, r.ptr);
        return spill();
    }
    Out& spill() {
        if (buf_.size() > (1 << 20)) flush();
        return *this;
    }
    std::ostream& os_;
    std::string buf_;
};

/// Writes what `write(Out&)` makes to `output`: "-" for stdout, else a file written whole
/// or not at all. Throws RuntimeFailure when it cannot.
template <class Write>
void write_text(const std::string& output, Write&& write) {
    if (output == "-") {
        std::ios::sync_with_stdio(false);
        Out out(std::cout);
        write(out);
        out.flush();
        std::cout.flush();
        if (!std::cout) throw RuntimeFailure("cannot write to stdout");
        return;
    }
    std::ostringstream text;
    {
        Out out(text);
        write(out);
    }
    write_file_atomically(output, text.str());
}

}  // namespace sr::tools

#include "sr/file/input.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "sr/util/big_array.h"

namespace sr {

namespace {

constexpr std::size_t kHead = 64 * 1024;   // what `content` decides from
constexpr std::size_t kChunk = 1 << 20;    // bytes read at a time

/// A byte below 0x20 other than tab, LF, VT, FF and CR (9 to 13), written without branches.
bool is_control(unsigned char c) { return (c < 9) | (static_cast<unsigned char>(c - 14) < 18); }

std::string byte_text(unsigned char c) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "0x%02X", c);
    return buf;
}

/// Closes a file descriptor that is not standard input.
struct Descriptor {
    int fd = -1;
    bool own = false;
    ~Descriptor() {
        if (own && fd >= 0) ::close(fd);
    }
};

/// The line holding byte `offset`, without its line end.
std::string_view line_around(std::string_view text, std::size_t offset) {
    const std::size_t start = offset == 0 ? 0 : text.rfind('\n', offset - 1) + 1;  // npos + 1 == 0
    std::size_t end = text.find_first_of("\r\n", offset);
    if (end == std::string_view::npos) end = text.size();
    return text.substr(start, end - start);
}

/// The first facet from `from` on with a vertex coordinate that is not finite, among the
/// complete facets of binary STL `bytes` (npos: none); `from` becomes the first facet not
/// yet complete.
std::uint64_t find_nonfinite_facet(std::string_view bytes, std::uint64_t& from) {
    constexpr std::size_t kHeader = 84, kFacet = 50;
    for (; kHeader + (from + 1) * kFacet <= bytes.size(); ++from) {
        const char* f = bytes.data() + kHeader + from * kFacet + 12;  // after the facet's normal
        for (int k = 0; k < 9; ++k) {
            float v;
            std::memcpy(&v, f + 4 * k, 4);
            if (!std::isfinite(v)) return from;
        }
    }
    return std::string_view::npos;
}

/// The checks of an input's bytes as they arrive: its format decided from its head, then
/// a text input's control bytes and a binary STL's facets. The bytes checked are those
/// held, which for an input read into a LineSink start at line `first_line`.
struct Checks {
    Checks(const InputFile& in, const std::function<Reading(std::string_view, bool)>& decide, std::uint64_t length)
        : length(length), in_(in), decide_(decide) {}

    /// Checks `bytes`, all that is held so far (`end`: all there is), and returns how many
    /// of them the input holds (fewer for a format that says its own length).
    std::size_t arrived(std::string_view bytes, bool end) {
        if (!decided_ && (bytes.size() >= kHead || end)) {
            const Reading r = decide_(bytes.substr(0, kChunk), in_.regular);
            text_ = r.content == Content::Text;
            stl_ = r.content == Content::BinaryStl;
            length = std::min(length, r.length);
            sink = text_ ? r.sink : nullptr;
            decided_ = true;
        }
        if (bytes.size() > length) bytes = bytes.substr(0, static_cast<std::size_t>(length));
        const FileLoc start{in_.name, 1, 1};
        if (decided_ && stl_) {
            const std::uint64_t bad = find_nonfinite_facet(bytes, facets_checked_);
            if (bad != std::string_view::npos)
                throw InputError(start, "facet " + std::to_string(bad + 1) +
                                            " has a vertex coordinate that is not a finite number (binary STL)");
        }
        if (decided_ && text_) {
            const std::size_t bad = find_control_byte(bytes, checked_);
            if (bad != std::string_view::npos) {
                const unsigned char c = static_cast<unsigned char>(bytes[bad]);
                throw InputError(locate(bytes, bad, in_.name, first_line),
                                 c == 0 ? "unexpected NUL byte (this is not a text file)"
                                        : "unexpected control character (byte " + byte_text(c) + ")",
                                 line_around(bytes, bad));
            }
            checked_ = bytes.size();
        }
        return bytes.size();
    }

    /// The first `n` bytes held, `lines` line ends among them, went to the sink.
    void taken(std::size_t n, int lines) {
        checked_ -= n;
        first_line = lines > INT_MAX - first_line ? INT_MAX : first_line + lines;  // past 2^31 lines, the last
    }

    std::uint64_t length;       ///< read at most this much
    LineSink* sink = nullptr;   ///< where a text input's lines go, once decided
    int first_line = 1;         ///< the line the bytes held start on

private:
    const InputFile& in_;
    const std::function<Reading(std::string_view, bool)>& decide_;
    bool decided_ = false, text_ = false, stl_ = false;
    std::uint64_t facets_checked_ = 0;
    std::size_t checked_ = 0;  // bytes checked so far
};

/// The bytes of regular file `fd` from `offset` on, up to `n` of them (fewer at its end or
/// where it cannot be read).
std::string read_at(int fd, std::uint64_t offset, std::size_t n) {
    std::string out(n, '\0');
    std::size_t got = 0;
    while (got < n) {
        const ssize_t r = ::pread(fd, out.data() + got, n - got, static_cast<off_t>(offset + got));
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) break;
        got += static_cast<std::size_t>(r);
    }
    out.resize(got);
    return out;
}

}  // namespace

std::size_t find_control_byte(std::string_view text, std::size_t from) {
    // 64 bytes at a time by a loop without branches over bytes, which the compiler
    // vectorises (an `|=` of bools it does not; measured 0.12 s against 1.0 s on 215 MB);
    // only a block that holds one is searched byte by byte.
    constexpr std::size_t kBlock = 64;
    const unsigned char* p = reinterpret_cast<const unsigned char*>(text.data());
    for (std::size_t i = from; i < text.size();) {
        if (i + kBlock <= text.size()) {
            unsigned char any = 0;
            for (std::size_t k = 0; k < kBlock; ++k) any |= static_cast<unsigned char>(is_control(p[i + k]));
            if (!any) {
                i += kBlock;
                continue;
            }
        }
        for (const std::size_t end = std::min(text.size(), i + kBlock); i < end; ++i)
            if (is_control(p[i])) return i;
    }
    return std::string_view::npos;
}

std::size_t count_line_ends(std::string_view text) {
    // As find_control_byte: 64 bytes at a time into a byte counter, which the compiler
    // vectorises (std::count widens every byte's count to 64 bits: 4 times slower here).
    constexpr std::size_t kBlock = 64;
    std::size_t n = 0, i = 0;
    for (; i + kBlock <= text.size(); i += kBlock) {
        unsigned char block = 0;
        for (std::size_t k = 0; k < kBlock; ++k) block = static_cast<unsigned char>(block + (text[i + k] == '\n'));
        n += block;
    }
    for (; i < text.size(); ++i) n += text[i] == '\n';
    return n;
}

std::string input_name(const std::string& path) { return path == "-" ? kStdinName : path; }

std::string input_folder(const std::string& path) {
    return path == "-" ? "" : std::filesystem::path(path).parent_path().string();
}

FileLoc locate(std::string_view text, std::size_t offset, const std::string& file, int first_line) {
    FileLoc loc{file, first_line, 1};
    std::size_t line_start = first_line == 1 && text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
    for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++loc.line;
            line_start = i + 1;
        }
    }
    loc.column = static_cast<int>(offset >= line_start ? offset - line_start + 1 : 1);
    return loc;
}

InputFile read_input(const std::string& path, std::uint64_t max_bytes,
                     const std::function<Reading(std::string_view head, bool regular)>& decide,
                     const NamedAt* named_at) {
    InputFile in;
    const bool from_stdin = path == "-";
    in.name = input_name(path);
    in.folder = input_folder(path);
    const FileLoc start{in.name, 1, 1};
    Descriptor d;
    if (from_stdin) {
        d.fd = 0;
    } else {
        d.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        d.own = true;
        if (d.fd < 0) {
            const int error = errno;
            if (!named_at) throw InputError(start, std::string("cannot open file: ") + std::strerror(error));
            const std::string what = named_at->role + " '" + path + "'";
            throw InputError(named_at->loc, error == ENOENT ? what + " not found"
                                                            : "cannot open " + what + ": " + std::strerror(error));
        }
    }
    struct stat st {};
    if (::fstat(d.fd, &st) != 0) throw InputError(start, std::string("cannot read file: ") + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) {
        if (!named_at) throw InputError(start, "is a directory, not a file");
        throw InputError(named_at->loc, named_at->role + " '" + path + "' is a directory, not a file");
    }
    in.id = {static_cast<std::uint64_t>(st.st_dev), static_cast<std::uint64_t>(st.st_ino)};
    in.regular = S_ISREG(st.st_mode);
    const std::string limit = std::to_string(max_bytes) + " bytes (--max-file-bytes)";
    if (in.regular && static_cast<std::uint64_t>(st.st_size) > max_bytes)
        throw InputError(start, "file of " + std::to_string(st.st_size) + " bytes is larger than the limit of " + limit);
    Checks checks(in, decide, max_bytes + 1);

    // Read into a BigArray: room for a regular file's whole size and the read that finds
    // its end, reserved at once (no copy on the way), huge-page-backed and not zero-filled
    // before the read overwrites it (a 215 MB OBJ read into a zero-filled string spent 1.1
    // of its 1.4 s so). Not mapped: a mapped file truncated by another process while it is
    // read would end this one with SIGBUS; read, it ends where the file does. Read into a
    // LineSink, the whole lines held go to it after each read, and the first pages of the
    // room serve again: only the head decided from is kept.
    auto buffer = std::make_shared<BigArray<char>>();
    in.storage = buffer;
    BigArray<char>& bytes = *buffer;
    if (in.regular) bytes.reserve(static_cast<std::size_t>(st.st_size) + kChunk);
    std::uint64_t taken = 0;             // bytes gone to the sink
    std::shared_ptr<std::string> head;  // read into a sink: the bytes decided from
    for (;;) {
        if (taken + bytes.size() > max_bytes) throw InputError(start, "input is larger than the limit of " + limit);
        const std::size_t old = bytes.size();
        const std::uint64_t total = taken + old;
        if (total >= checks.length) break;  // as long as its format says
        std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(kChunk, checks.length - total));
        // A regular file: as much as it holds and one byte more to find its end.
        if (in.regular && total <= static_cast<std::uint64_t>(st.st_size))
            want = std::min(want, static_cast<std::size_t>(static_cast<std::uint64_t>(st.st_size) - total + 1));
        bytes.resize(old + want);
        ssize_t got;
        do got = ::read(d.fd, bytes.data() + old, want);
        while (got < 0 && errno == EINTR);
        if (got < 0) {
            const int error = errno;
            throw InputError(start, error == EISDIR ? std::string("is a directory, not a file")
                                                    : std::string("cannot read file: ") + std::strerror(error));
        }
        bytes.resize(old + static_cast<std::size_t>(got));
        const bool end = got == 0;
        const bool deciding = checks.sink == nullptr;
        bytes.resize(checks.arrived(std::string_view(bytes.data(), bytes.size()), end));
        if (LineSink* sink = checks.sink) {
            if (deciding) {  // just decided: what it was decided from is kept, and the sink told the file's size
                head = std::make_shared<std::string>(bytes.data(), std::min(bytes.size(), kChunk));
                in.storage = head;
                if (in.regular)
                    sink->plan(static_cast<std::uint64_t>(st.st_size),
                               [&](std::uint64_t offset, std::size_t n) { return read_at(d.fd, offset, n); });
            }
            // The whole lines held (at the end, all of them), then what follows moved up.
            const std::string_view held(bytes.data(), bytes.size());
            const std::size_t last = held.rfind('\n');
            const std::size_t n = end ? held.size() : last == std::string_view::npos ? 0 : last + 1;
            if (n > 0) {
                const int lines = static_cast<int>(count_line_ends(held.substr(0, n)));
                sink->take(held.substr(0, n), checks.first_line);
                checks.taken(n, lines);
                bytes.erase(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n));
                taken += n;
            }
        }
        if (end) break;
    }
    in.bytes = head ? std::string_view(*head) : std::string_view(bytes.data(), bytes.size());
    return in;
}

InputFile read_text_input(const std::string& path, std::uint64_t max_bytes, const NamedAt* named_at) {
    return read_input(path, max_bytes, [](std::string_view, bool) { return Reading{}; }, named_at);
}

}  // namespace sr

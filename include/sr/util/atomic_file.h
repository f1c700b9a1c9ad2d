#pragma once
/// A file written whole or not at all. The bytes go to a temporary file beside the target
/// (`.NAME.tmpPID.EXT`, so the extension still names the format); every write is checked,
/// the file is flushed to disk (fsync) and closed, each result checked, and only then
/// renamed over the target. A failure of any kind — a short write, a full disk, a file-size
/// limit, SIGINT, SIGTERM, SIGHUP or SIGQUIT while the file is open — removes the temporary
/// and leaves a pre-existing target as it was.
#include <cstddef>
#include <string>
#include <string_view>

namespace sr {

class AtomicFile {
public:
    /// Creates the temporary beside `target`. Throws RuntimeFailure (with the reason) if it
    /// cannot be created.
    explicit AtomicFile(std::string target);
    /// Removes the temporary unless commit() succeeded.
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    /// Appends `n` bytes; throws RuntimeFailure on any failure (the temporary is removed).
    void write(const void* data, std::size_t n);
    /// Flushes, closes and renames the temporary over the target; throws RuntimeFailure.
    void commit();

    /// Whether an AtomicFile for `target` can be made: its folder exists and can be
    /// written, and it is not itself a folder; `why` says why not. For checking an output
    /// before the work that fills it.
    static bool can_write(const std::string& target, std::string& why);

    const std::string& target() const { return target_; }
    const std::string& temporary() const { return temporary_; }

private:
    [[noreturn]] void fail(int error);
    void discard();

    std::string target_, temporary_;
    int fd_ = -1;
    int slot_ = -1;  // the signal handler's record of the temporary
};

/// Whether two output names are one file as AtomicFile writes them: the same folder (`.`,
/// `..` and symbolic links resolved) and the same name in it (a link there is replaced,
/// not followed). Two outputs of one run must not be.
bool same_file(const std::string& a, const std::string& b);

/// Writes `bytes` to `path` through an AtomicFile.
void write_file_atomically(const std::string& path, std::string_view bytes);

}  // namespace sr

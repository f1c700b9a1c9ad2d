#include "sr/util/atomic_file.h"

#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>

#include "sr/util/error.h"

namespace sr {

namespace {

// The temporaries open in this process, for the signal handler: fixed slots of plain
// characters, so that the handler reads them without allocating or locking.
struct Slot {
    std::atomic<bool> used{false};
    char path[PATH_MAX];
};
constexpr int kSlots = 16;
Slot slots[kSlots];

// The signals that end a program from outside. While a temporary is open each of them
// (unless it was ignored) removes every temporary, then acts as it did before. SIGXFSZ (a
// file-size limit reached) is ignored meanwhile, so that the write fails with EFBIG and is
// reported, instead of killing the program with the temporary left behind.
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};
constexpr int kSignalCount = sizeof kSignals / sizeof kSignals[0];
struct sigaction previous[kSignalCount];
bool handled[kSignalCount];
struct sigaction previous_xfsz;
std::mutex registry;
int open_files = 0;  // temporaries open, under `registry`

extern "C" void remove_temporaries(int sig) {
    for (Slot& s : slots)
        if (s.used.load(std::memory_order_acquire)) ::unlink(s.path);  // async-signal-safe
    for (int i = 0; i < kSignalCount; ++i)
        if (kSignals[i] == sig) ::sigaction(sig, &previous[i], nullptr);
    ::raise(sig);  // delivered with the previous action once this handler returns
}

int register_temporary(const std::string& path) {
    std::lock_guard<std::mutex> lock(registry);
    int slot = -1;
    for (int i = 0; i < kSlots && slot < 0; ++i)
        if (!slots[i].used.load(std::memory_order_relaxed)) slot = i;
    if (slot < 0 || path.size() >= PATH_MAX) return -1;  // not covered by the handler; still written safely
    std::memcpy(slots[slot].path, path.c_str(), path.size() + 1);
    slots[slot].used.store(true, std::memory_order_release);
    if (open_files++ == 0) {
        struct sigaction act {};
        act.sa_handler = remove_temporaries;
        sigemptyset(&act.sa_mask);
        for (int i = 0; i < kSignalCount; ++i) {
            ::sigaction(kSignals[i], nullptr, &previous[i]);
            handled[i] = previous[i].sa_handler != SIG_IGN;  // an ignored signal stays ignored
            if (handled[i]) ::sigaction(kSignals[i], &act, nullptr);
        }
        struct sigaction ignore {};
        ignore.sa_handler = SIG_IGN;
        sigemptyset(&ignore.sa_mask);
        ::sigaction(SIGXFSZ, &ignore, &previous_xfsz);
    }
    return slot;
}

void unregister_temporary(int slot) {
    if (slot < 0) return;
    std::lock_guard<std::mutex> lock(registry);
    slots[slot].used.store(false, std::memory_order_release);
    if (--open_files == 0) {
        for (int i = 0; i < kSignalCount; ++i)
            if (handled[i]) ::sigaction(kSignals[i], &previous[i], nullptr);
        ::sigaction(SIGXFSZ, &previous_xfsz, nullptr);
    }
}

}  // namespace

AtomicFile::AtomicFile(std::string target) : target_(std::move(target)) {
    namespace fs = std::filesystem;
    const fs::path t(target_);
    std::string prefix(1, '.');
    prefix.append(t.stem().string()).append(".tmp").append(std::to_string(::getpid()));
    // Registered before it exists, so that no signal can leave it behind.
    for (int attempt = 0; fd_ < 0; ++attempt) {
        std::string name = prefix;
        if (attempt) name.append("-").append(std::to_string(attempt));
        temporary_ = (t.parent_path() / name.append(t.extension().string())).string();
        slot_ = register_temporary(temporary_);
        fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd_ >= 0) break;
        const int error = errno;
        unregister_temporary(slot_);
        slot_ = -1;
        if (error != EEXIST || attempt >= 100) {
            temporary_.clear();
            throw RuntimeFailure("cannot write '" + target_ + "': " + std::strerror(error));
        }
    }
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    if (!temporary_.empty()) ::unlink(temporary_.c_str());
    temporary_.clear();
    unregister_temporary(slot_);
    slot_ = -1;
}

void AtomicFile::fail(int error) {
    discard();
    throw RuntimeFailure("cannot write '" + target_ + "': " + std::strerror(error));
}

void AtomicFile::write(const void* data, std::size_t n) {
    if (fd_ < 0) throw RuntimeFailure("cannot write '" + target_ + "': the file is closed");
    const char* p = static_cast<const char*>(data);
    while (n > 0) {
        const ssize_t done = ::write(fd_, p, n);
        if (done < 0) {
            if (errno == EINTR) continue;
            fail(errno);
        }
        if (done == 0) fail(ENOSPC);  // a write that makes no progress: the disk is full
        p += done;
        n -= static_cast<std::size_t>(done);
    }
}

void AtomicFile::commit() {
    if (fd_ < 0) throw RuntimeFailure("cannot write '" + target_ + "': the file is closed");
    if (::fsync(fd_) != 0 && errno != EINVAL) fail(errno);  // EINVAL: a file that cannot be synced (a pipe)
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail(errno);
    if (::rename(temporary_.c_str(), target_.c_str()) != 0) fail(errno);
    temporary_.clear();
    unregister_temporary(slot_);
    slot_ = -1;
    // The rename itself reaches the disk with the folder's entry.
    const std::string folder = std::filesystem::path(target_).parent_path().string();
    const int dir = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
}

bool AtomicFile::can_write(const std::string& target, std::string& why) {
    namespace fs = std::filesystem;
    const fs::path p(target);
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
        why = "cannot write '" + target + "': it is a folder";
        return false;
    }
    const fs::path parent = p.parent_path().empty() ? fs::path(".") : p.parent_path();
    if (!fs::is_directory(parent, ec)) {
        why = "output folder '" + parent.string() + (fs::exists(parent, ec) ? "' is not a folder" : "' does not exist");
        return false;
    }
    if (::access(parent.c_str(), W_OK | X_OK) != 0) {
        why = "cannot write in the output folder '" + parent.string() + "'";
        return false;
    }
    return true;
}

bool same_file(const std::string& a, const std::string& b) {
    namespace fs = std::filesystem;
    // The folder resolved, the name as written: a file is written by renaming over the
    // name, which replaces a symbolic link there rather than its target.
    auto resolved = [](const std::string& name) {
        std::error_code ec;
        const fs::path p = fs::absolute(name, ec).lexically_normal();
        const fs::path folder = fs::weakly_canonical(p.parent_path(), ec);
        return ec ? p : folder / p.filename();
    };
    return resolved(a) == resolved(b);
}

void write_file_atomically(const std::string& path, std::string_view bytes) {
    AtomicFile f(path);
    f.write(bytes.data(), bytes.size());
    f.commit();
}

}  // namespace sr

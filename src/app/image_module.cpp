#include "image_module.h"

#include <dlfcn.h>

#include <cstring>
#include <filesystem>
#include <future>
#include <mutex>
#include <string>
#include <vector>

#include "sr/util/error.h"

namespace sr::image_io {
namespace fs = std::filesystem;

namespace {

/// The loaded module's table, or the reason it could not be loaded.
struct Loaded {
    const sr_image_io_table_v1* table = nullptr;
    std::string error;
};

/// Where the module may be: beside the program (the build tree), and in the library folder
/// of an installed tree, relative to the program and at this build's install prefix.
std::vector<std::string> candidates() {
    std::vector<std::string> paths;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        paths.push_back((exe.parent_path() / SR_IMAGE_IO_NAME).string());
        paths.push_back((exe.parent_path() / SR_IMAGE_IO_RELATIVE / SR_IMAGE_IO_NAME).lexically_normal().string());
    }
    paths.emplace_back(SR_IMAGE_IO_INSTALLED);
    return paths;
}

Loaded load() {
    Loaded r;
    for (const std::string& path : candidates()) {
        std::error_code ec;
        if (!fs::exists(path, ec)) continue;
        void* handle = ::dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL);
        if (!handle) {
            r.error = ::dlerror();
            return r;
        }
        auto entry = reinterpret_cast<sr_image_io_entry>(::dlsym(handle, SR_IMAGE_IO_SYMBOL));
        const sr_image_io_table_v1* t = entry ? entry() : nullptr;
        if (!t || std::strcmp(t->build_id, SR_BUILD_ID) != 0) {
            r.error = path + " is from another build (expected build " SR_BUILD_ID ")";
            ::dlclose(handle);
            return r;
        }
        r.table = t;  // kept loaded for the life of the process
        return r;
    }
    r.error = "the image module " SR_IMAGE_IO_NAME " is neither beside the program nor in " SR_IMAGE_IO_INSTALLED;
    return r;
}

std::mutex loader_mutex;
std::shared_future<Loaded> loader;

/// Starts loading once; `background` runs it on its own thread.
std::shared_future<Loaded> start(bool background) {
    std::lock_guard<std::mutex> lock(loader_mutex);
    if (!loader.valid()) loader = std::async(background ? std::launch::async : std::launch::deferred, load).share();
    return loader;
}

}  // namespace

void preload() {
#ifndef __SANITIZE_ADDRESS__
    start(true);
#else
    // LeakSanitizer (GCC 12) misreads the dynamic TLS that a module loaded on another thread
    // gives the main thread ("DTLS ... Tracer caught signal 11" at exit): under the
    // sanitizers the module is loaded on first use, on the thread that uses it.
#endif
}

const sr_image_io_table_v1& table() {
    const Loaded& l = start(false).get();
    if (!l.table) throw RuntimeFailure("cannot load the image reader and writer: " + l.error);
    return *l.table;
}

}  // namespace sr::image_io

#include "sr/app/image_file.h"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <mutex>

#include "../image_io/module.h"
#include "sr/util/error.h"

namespace sr {
namespace fs = std::filesystem;

namespace {

/// The loaded module, or the reason it could not be loaded.
struct Loaded {
    const image_io::Module* module = nullptr;
    std::string error;
};

/// Where the module may be: $SR_IMAGE_IO_MODULE; beside the program (the build tree); in
/// the library folder of an installed tree, relative to the program and absolute.
std::vector<std::string> module_candidates() {
    std::vector<std::string> paths;
    if (const char* env = std::getenv("SR_IMAGE_IO_MODULE")) paths.emplace_back(env);
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        paths.push_back((exe.parent_path() / SR_IMAGE_IO_NAME).string());
        paths.push_back((exe.parent_path() / SR_IMAGE_IO_RELATIVE / SR_IMAGE_IO_NAME).lexically_normal().string());
    }
    paths.emplace_back(SR_IMAGE_IO_INSTALLED);
    return paths;
}

Loaded load_module() {
    Loaded r;
    for (const std::string& path : module_candidates()) {
        if (!fs::exists(path)) continue;
        void* handle = ::dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL);
        if (!handle) {
            r.error = ::dlerror();
            return r;
        }
        using Entry = const image_io::Module* (*)();
        auto entry = reinterpret_cast<Entry>(::dlsym(handle, image_io::kSymbol));
        const image_io::Module* m = entry ? entry() : nullptr;
        if (!m || m->version != image_io::kVersion) {
            r.error = path + " is not this build's image module";
            return r;
        }
        r.module = m;  // kept loaded for the life of the process
        return r;
    }
    r.error = "the image module " SR_IMAGE_IO_NAME " is not beside the program nor in " SR_IMAGE_IO_INSTALLED;
    return r;
}

std::mutex loader_mutex;
std::shared_future<Loaded> loader;

/// Starts loading the module once; `background` runs it on its own thread.
std::shared_future<Loaded> start_loading(bool background) {
    std::lock_guard<std::mutex> lock(loader_mutex);
    if (!loader.valid())
        loader = std::async(background ? std::launch::async : std::launch::deferred, load_module).share();
    return loader;
}

const image_io::Module& module() {
    const Loaded& l = start_loading(false).get();
    if (!l.module) throw RuntimeFailure("cannot load the image reader and writer: " + l.error);
    return *l.module;
}

std::string lower_extension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

/// The OpenImageIO format to use for `path`: "pnm" for the paper's `.img`, else by extension.
std::string format_for(const std::string& path) {
    std::string ext = lower_extension(path);
    return ext == ".img" ? "pnm" : ext.empty() ? "" : ext.substr(1);
}

bool is_float_format(const std::string& ext) { return ext == ".exr" || ext == ".hdr" || ext == ".pfm"; }

}  // namespace

void preload_image_io() {
#ifndef __SANITIZE_ADDRESS__
    start_loading(true);
#else
    // LeakSanitizer (GCC 12) misreads the dynamic TLS that a module loaded on another thread
    // gives the main thread ("DTLS ... Tracer caught signal 11" at exit): under the
    // sanitizers the module is loaded on first use, on the thread that uses it.
#endif
}

const std::vector<std::string>& formats_always_writable() {
    // OpenImageIO's core plugins, in every build of it (tests/scene/image_test.cpp writes
    // each): for these, checking an output name need not wait for the module.
    static const std::vector<std::string> formats{"png", "pnm", "ppm", "pgm", "pbm", "tif", "tiff",
                                                  "exr", "jpg", "jpeg", "hdr", "bmp", "tga"};
    return formats;
}

bool check_output_name(const std::string& path, std::string& why) {
    std::string fmt = format_for(path);
    if (fmt.empty()) {
        why = "output '" + path + "' has no extension to choose a format by (.png, .exr, .img, ...)";
        return false;
    }
    fs::path parent = fs::path(path).parent_path();
    std::error_code ec;
    if (!parent.empty() && !fs::is_directory(parent, ec)) {
        why = "output folder '" + parent.string() + "' does not exist";
        return false;
    }
    const auto& known = formats_always_writable();
    if (std::find(known.begin(), known.end(), fmt) == known.end() && !module().can_write(fmt)) {
        why = "unknown output format '." + fmt + "' for '" + path + "'";
        return false;
    }
    return true;
}

void write_image(const std::string& path, const Image& img, const WriteOptions& opt) {
    std::string why;
    if (!check_output_name(path, why)) throw RuntimeFailure(why);
    const std::string ext = lower_extension(path);
    WriteOptions o = opt;
    o.mono = opt.mono || ext == ".pgm";

    // Temporary file beside the output, with the same extension so the format matches.
    fs::path target(path);
    std::string tmp_name(1, '.');
    tmp_name.append(target.stem().string()).append(".tmp").append(std::to_string(::getpid()));
    tmp_name.append(target.extension().string());
    const fs::path tmp = target.parent_path() / tmp_name;
    std::error_code ec;
    if (!module().write(tmp.string(), format_for(path), is_float_format(ext), img, o, why)) {
        fs::remove(tmp, ec);
        throw RuntimeFailure("cannot write '" + path + "': " + why);
    }
    fs::rename(tmp, target, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw RuntimeFailure("cannot write '" + path + "': " + ec.message());
    }
}

Image read_image(const std::string& path, int* channels) {
    Image img;
    int n = 0;
    std::string why;
    if (!module().read(path, img, n, why)) throw RuntimeFailure("cannot read '" + path + "': " + why);
    if (channels) *channels = n;
    return img;
}

}  // namespace sr

// The image I/O module (see module.h): OpenImageIO behind a table of plain C functions.
#include "module.h"

#include <cstdio>
#include <exception>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

namespace {

void set_error(char* error, std::size_t size, const std::string& what) {
    if (size > 0) std::snprintf(error, size, "%s", what.c_str());
}

/// OpenImageIO's own error text, or `fallback`; reading it also clears it.
std::string oiio_error(const std::string& own, const char* fallback) {
    std::string global = OIIO::geterror();
    return !own.empty() ? own : !global.empty() ? global : fallback;
}

/// Runs `body` (which returns 1 or 0 with `error` set); an exception becomes 0 with its
/// message, so that none crosses the module's C boundary.
template <class Body>
int guarded(char* error, std::size_t error_size, Body&& body) {
    try {
        return body();
    } catch (const std::bad_alloc&) {
        set_error(error, error_size, "out of memory");
    } catch (const std::exception& e) {
        set_error(error, error_size, e.what());
    }
    return 0;
}

/// Encoded bytes kept in memory: the writers never touch the file themselves, so that every
/// write to it is the caller's, checked (a full disk cannot pass unnoticed, and a codec
/// cannot end the process over one). A failed allocation is a short write, not an exception
/// thrown through the codec's C code.
class MemoryOutput : public OIIO::Filesystem::IOVecOutput {
public:
    std::size_t write(const void* buf, std::size_t size) override {
        try {
            return IOVecOutput::write(buf, size);
        } catch (const std::bad_alloc&) {
            failed = true;
            return 0;
        }
    }
    std::size_t pwrite(const void* buf, std::size_t size, std::int64_t offset) override {
        try {
            return IOVecOutput::pwrite(buf, size, offset);
        } catch (const std::bad_alloc&) {
            failed = true;
            return 0;
        }
    }
    bool failed = false;
};

int encode(const char* name, const char* format, int width, int height, int channels, int float_out, float gamma,
           sr_image_rows rows, void* rows_context, const char* const* attributes, int attribute_count,
           sr_image_sink sink, void* sink_context, char* error, std::size_t error_size) {
    return guarded(error, error_size, [&] {
        std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(format);
        if (!out) {
            set_error(error, error_size, oiio_error("", "no writer for this format"));
            return 0;
        }
        if (!out->supports("ioproxy")) {
            set_error(error, error_size, std::string("the ") + format + " writer cannot write to memory");
            return 0;
        }
        OIIO::ImageSpec spec(width, height, channels, float_out ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
        for (int i = 0; i < attribute_count; ++i) spec.attribute(attributes[2 * i], attributes[2 * i + 1]);
        if (gamma != 1.0f) spec.attribute("oiio:Gamma", gamma);
        MemoryOutput memory;
        out->set_ioproxy(&memory);
        if (!out->open(name, spec)) {
            set_error(error, error_size, oiio_error(out->geterror(), "cannot start the file"));
            return 0;
        }
        // Row by row: no second copy of the image. 8-bit values are OpenImageIO's conversion
        // of the floats, round(255 · I).
        // A codec's own message for a failed write of ours is "out of memory".
        auto failed = [&](const char* fallback) {
            set_error(error, error_size, memory.failed ? "out of memory" : oiio_error(out->geterror(), fallback));
            return 0;
        };
        std::vector<float> row(static_cast<std::size_t>(width) * channels);
        for (int y = 0; y < height; ++y) {
            rows(rows_context, y, row.data());
            if (!out->write_scanline(y, 0, OIIO::TypeDesc::FLOAT, row.data())) return failed("cannot encode the image");
        }
        if (!out->close() || memory.failed) return failed("cannot finish the file");
        const std::vector<unsigned char>& bytes = memory.buffer();
        if (!sink(sink_context, bytes.data(), bytes.size())) {
            set_error(error, error_size, "");
            return 0;
        }
        return 1;
    });
}

int read(const char* path, sr_image_buffer buffer, void* buffer_context, char* error, std::size_t error_size) {
    return guarded(error, error_size, [&] {
        auto in = OIIO::ImageInput::open(path);
        if (!in) {
            set_error(error, error_size, oiio_error("", "cannot open it"));
            return 0;
        }
        const OIIO::ImageSpec& spec = in->spec();
        float* data = buffer(buffer_context, spec.width, spec.height, spec.nchannels);
        if (!data) {
            set_error(error, error_size, "out of memory");
            return 0;
        }
        if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data)) {
            set_error(error, error_size, oiio_error(in->geterror(), "cannot read the pixels"));
            return 0;
        }
        return 1;
    });
}

const sr_image_io_table_v1 table{SR_BUILD_ID, encode, read};

}  // namespace

extern "C" __attribute__((visibility("default"))) const sr_image_io_table_v1* sr_image_io_v1() { return &table; }

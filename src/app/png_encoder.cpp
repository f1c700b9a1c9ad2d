// PNG written here, its rows deflated in bands on the render's threads.
//
// A PNG's pixels are one zlib stream, but a deflate stream is a sequence of blocks, and a
// block may end at a byte boundary after an empty stored block (a sync flush). So bands of
// rows are deflated independently, each as raw deflate ending in a sync flush (the last
// one in the final block), and joined behind one zlib header; the stream's Adler-32 is the
// bands' sums combined. That is how pigz parallelises gzip. Each band starts with an empty
// window, which costs a little size; the band's height depends on the image's width only,
// so the bytes are the same at any thread count.
#include <algorithm>
#include <new>
#include <string>

#include <zlib.h>

#include "image_encoders.h"
#include "sr/util/parallel.h"

namespace sr::encoders {

namespace {

/// deflate refused its input (it cannot, short of memory): the encoder failed.
struct DeflateFailed {};

/// The raw (filtered) bytes of one band: enough rows to keep the threads busy, few enough
/// that a worker's buffers stay in its cache.
constexpr std::size_t kBandBytes = 128 * 1024;
/// deflate's level: 2 is several times faster than the default 6 for a file about a
/// fifth larger (a rendered 1024x768 image: 0.02 s against 0.1 s).
constexpr int kLevel = 2;

void put32(std::vector<std::uint8_t>& o, std::uint32_t v) {
    const std::uint8_t b[4] = {static_cast<std::uint8_t>(v >> 24), static_cast<std::uint8_t>(v >> 16),
                               static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v)};
    o.insert(o.end(), b, b + 4);
}

/// A chunk: length, type, data (the parts given, one after another), CRC of type and data.
template <class... Parts>
void chunk(std::vector<std::uint8_t>& o, const char (&type)[5], const Parts&... parts) {
    put32(o, static_cast<std::uint32_t>((std::size_t{0} + ... + parts.size())));
    const std::size_t start = o.size();
    o.insert(o.end(), type, type + 4);
    (o.insert(o.end(), parts.begin(), parts.end()), ...);
    put32(o, static_cast<std::uint32_t>(crc32(0, o.data() + start, static_cast<uInt>(o.size() - start))));
}

/// One worker's deflate state and row buffers, kept from band to band (deflate's state is
/// a quarter of a megabyte: made once per worker, not per band).
struct Worker {
    z_stream z{};
    bool live = false;
    std::vector<float> values;
    std::vector<std::uint8_t> above, row, raw, deflated;
    ~Worker() {
        if (live) deflateEnd(&z);
    }
};

/// A band's output: its deflated bytes and the Adler-32 of its raw bytes.
struct Band {
    std::vector<std::uint8_t> bytes;
    uLong adler = 0, raw_size = 0;
};

struct Encoding {
    int width, height, channels, band_rows;
    RowSource rows;
    void* context;

    void bytes_of(Worker& w, int y, std::vector<std::uint8_t>& out) const {
        rows(context, y, w.values.data());
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = to_byte(w.values[i]);
    }

    /// Filters rows [y0, y1): each row against the row above (filter type 2), the image's
    /// first row as it is (type 0); then deflates them.
    void encode(int band, Worker& w, Band& out) const {
        const std::size_t row_bytes = static_cast<std::size_t>(width) * channels;
        const int y0 = band * band_rows, y1 = std::min(height, y0 + band_rows);
        w.values.resize(row_bytes);
        w.above.assign(row_bytes, 0);
        w.row.resize(row_bytes);
        w.raw.resize(static_cast<std::size_t>(y1 - y0) * (row_bytes + 1));
        if (y0 > 0) bytes_of(w, y0 - 1, w.above);
        std::uint8_t* r = w.raw.data();
        for (int y = y0; y < y1; ++y) {
            bytes_of(w, y, w.row);
            *r++ = y == 0 ? 0 : 2;
            for (std::size_t i = 0; i < row_bytes; ++i) r[i] = static_cast<std::uint8_t>(w.row[i] - w.above[i]);
            r += row_bytes;
            w.above.swap(w.row);
        }
        if (!w.live) {
            if (deflateInit2(&w.z, kLevel, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) throw std::bad_alloc();
            w.live = true;
        } else if (deflateReset(&w.z) != Z_OK) {
            throw DeflateFailed{};
        }
        const bool last = y1 == height;
        // deflateBound covers a finished stream; a sync flush adds at most its 5 bytes and
        // the bits of an unfinished block, so 64 more leave room for either. The room is
        // the worker's, kept from band to band; the band keeps only what was written.
        const std::size_t room = deflateBound(&w.z, static_cast<uLong>(w.raw.size())) + 64;
        if (w.deflated.size() < room) w.deflated.resize(room);
        w.z.next_in = w.raw.data();
        w.z.avail_in = static_cast<uInt>(w.raw.size());
        w.z.next_out = w.deflated.data();
        w.z.avail_out = static_cast<uInt>(w.deflated.size());
        const int rc = deflate(&w.z, last ? Z_FINISH : Z_SYNC_FLUSH);
        if (rc != (last ? Z_STREAM_END : Z_OK) || w.z.avail_in != 0) throw DeflateFailed{};
        out.bytes.assign(w.deflated.begin(), w.deflated.end() - w.z.avail_out);
        out.adler = adler32(adler32(0, nullptr, 0), w.raw.data(), static_cast<uInt>(w.raw.size()));
        out.raw_size = static_cast<uLong>(w.raw.size());
    }
};

}  // namespace

bool have_png() { return true; }

bool encode_png(int width, int height, int channels, RowSource rows, void* context,
                const std::vector<std::pair<std::string, std::string>>& attributes, int threads,
                std::vector<std::uint8_t>& out, std::string& error) {
    if (width <= 0 || height <= 0) {
        error = "the image is empty";
        return false;
    }
    try {
        const std::size_t row_bytes = static_cast<std::size_t>(width) * channels + 1;
        const int band_rows = static_cast<int>(std::max<std::size_t>(1, kBandBytes / row_bytes));
        const int bands = (height + band_rows - 1) / band_rows;
        std::vector<Band> band(static_cast<std::size_t>(bands));
        std::vector<Worker> workers(static_cast<std::size_t>(std::max(1, std::min(threads, bands))));
        const Encoding enc{width, height, channels, band_rows, rows, context};
        parallel_for(bands, static_cast<int>(workers.size()),
                     [&](int b, int wk) { enc.encode(b, workers[static_cast<std::size_t>(wk)], band[b]); });

        std::size_t total = 0;
        for (const Band& b : band) total += b.bytes.size() + 12;
        // All at once: growing by doubling would copy the file into fresh pages again and again.
        out.reserve(out.size() + 1024 + total);
        static const std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
        out.insert(out.end(), signature, signature + 8);
        std::vector<std::uint8_t> ihdr;
        put32(ihdr, static_cast<std::uint32_t>(width));
        put32(ihdr, static_cast<std::uint32_t>(height));
        // 8 bits a sample; grey (0) or RGB (2); deflate, adaptive filters, no interlace.
        const std::uint8_t rest[5] = {8, static_cast<std::uint8_t>(channels == 1 ? 0 : 2), 0, 0, 0};
        ihdr.insert(ihdr.end(), rest, rest + 5);
        chunk(out, "IHDR", ihdr);
        for (const auto& [key, value] : attributes) {
            // A text chunk: a keyword of 1 to 79 Latin-1 characters, a zero, the text. The
            // description is `Description`, as OpenImageIO names it.
            std::string text = key == "ImageDescription" ? "Description" : key.substr(0, 79);
            text.push_back('\0');
            text += value;
            chunk(out, "tEXt", text);
        }
        // The zlib header: deflate with a 32 KiB window, level "fast", its check bits.
        const std::vector<std::uint8_t> header{0x78, 0x5e};
        static const std::vector<std::uint8_t> none;
        uLong adler = band[0].adler;
        for (std::size_t b = 1; b < band.size(); ++b)
            adler = adler32_combine(adler, band[b].adler, static_cast<z_off_t>(band[b].raw_size));
        std::vector<std::uint8_t> trailer;
        put32(trailer, static_cast<std::uint32_t>(adler));
        for (std::size_t b = 0; b < band.size(); ++b)
            chunk(out, "IDAT", b == 0 ? header : none, band[b].bytes, b + 1 == band.size() ? trailer : none);
        chunk(out, "IEND", none);
        return true;
    } catch (const std::bad_alloc&) {
        error = "out of memory";
        return false;
    } catch (const DeflateFailed&) {
        error = "the PNG encoder failed";
        return false;
    }
}

}  // namespace sr::encoders

#pragma once
/// The image I/O module's boundary: the only code that calls OpenImageIO to read or write
/// files is a shared object loaded on first use (or ahead of it, on a thread of its own),
/// because OpenImageIO on Debian 12 brings ~260 shared libraries whose loading costs
/// ~0.35 s of CPU per process: a program that fails on its input, or has not finished
/// rendering yet, need not wait for it. See docs/architecture.md.
///
/// The boundary is plain C — pointers, sizes, callbacks — so that the module and the
/// program need agree on nothing but this table, and the table carries the build
/// identifier of the build that made it: a module from another build is refused.
#include <stddef.h>

extern "C" {

/// Receives encoded bytes in order; returns 0 when it could not take them.
typedef int (*sr_image_sink)(void* context, const void* bytes, size_t size);
/// Fills `row` (width × channels floats, channel-interleaved) with the values of row `y`.
typedef void (*sr_image_rows)(void* context, int y, float* row);
/// Gives a buffer for width × height × channels floats (or null): where a read image goes.
typedef float* (*sr_image_buffer)(void* context, int width, int height, int channels);

struct sr_image_io_table_v1 {
    const char* build_id;  ///< SR_BUILD_ID of the build that made the module
    /// Encodes a width × height image of `channels` (1 or 3) in `format` (an OpenImageIO
    /// format name: "png", "pnm", "openexr", ...; `name`, the file's name, chooses among a
    /// format's variants, as `.pgm` and `.ppm` do) into `sink`: 8 bits a channel, or 32-bit
    /// floats if `float_out`. `gamma` other than 1 is recorded as the encoding gamma.
    /// `attributes` holds `attribute_count` (name, value) pairs of strings for the file's
    /// metadata. Returns 1 on success, else 0 with `error` set (empty if the sink refused).
    int (*encode)(const char* name, const char* format, int width, int height, int channels, int float_out,
                  float gamma, sr_image_rows rows, void* rows_context, const char* const* attributes,
                  int attribute_count, sr_image_sink sink, void* sink_context, char* error, size_t error_size);
    /// Reads the image file at `path` as floats into the buffer `buffer` gives. Returns 1 on
    /// success, else 0 with `error` set.
    int (*read)(const char* path, sr_image_buffer buffer, void* buffer_context, char* error, size_t error_size);
};

/// The symbol the module exports: returns its table.
typedef const struct sr_image_io_table_v1* (*sr_image_io_entry)(void);
#define SR_IMAGE_IO_SYMBOL "sr_image_io_v1"

}  // extern "C"

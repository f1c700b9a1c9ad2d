// sr-image-hash IMAGE: the 64-bit fingerprint (sr/util/fingerprint.h) of an image file's
// float pixels (RGB, row after row), the same number a renderer's --stats prints as hash.image. For recording the reference
// renders of tests/reference with any build (tests/reference/make.sh).
#include <cstdio>
#include <exception>

#include "sr/app/image_file.h"
#include "sr/geometry/hash.h"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: sr-image-hash IMAGE\n");
        return 2;
    }
    try {
        std::printf("%s\n", sr::hex64(sr::image_hash(sr::read_image(argv[1]))).c_str());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "sr-image-hash: error: %s\n", e.what());
        return 1;
    }
}

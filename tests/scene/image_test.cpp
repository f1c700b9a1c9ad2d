// The one image writer (docs/illumination.md, docs/cli.md): formats by extension through OpenImageIO, `.img` as
// binary PNM, mono luminance, 8-bit rounding, float precision in EXR, gamma, and writes
// that fail without touching an existing file. What the programs write through it:
// program_output_test.cpp.
#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include "image_bytes.h"
#include "scene_test_util.h"
#include "sr/util/atomic_file.h"
#include "support/test_support.h"
#include "sr/app/image_file.h"

namespace {

using scenetest::folder_entries;
using scenetest::bytes_of;

sr::Image row(std::initializer_list<glm::vec3> pixels) {
    sr::Image img(static_cast<int>(pixels.size()), 1);
    std::copy(pixels.begin(), pixels.end(), img.pixels.begin());
    return img;
}

TEST(ImageWriter, PngStoresRound255I) {
    srtest::TempDir dir;
    const float third = 100.0f / 255.0f;
    sr::Image img = row({{0.5f, third, 0.0f}, {1.0f, 0.25f, 0.75f}, {1.5f, -0.5f, 0.998f}, {0.0019f, 0.002f, 0.5f / 255}});
    sr::write_image(dir.file("o.png"), img, {});
    int ch = 0;
    std::vector<int> b = bytes_of(dir.file("o.png"), &ch);
    EXPECT_EQ(ch, 3);
    // 0.5 -> 127.5 -> 128; 100/255 -> 100; 0.25 -> 63.75 -> 64; 0.75 -> 191.25 -> 191;
    // clamped 1.5 -> 255 and -0.5 -> 0; 0.998 -> 254.49 -> 254; 0.0019 -> 0.48 -> 0;
    // 0.002 -> 0.51 -> 1; 0.5/255 -> 0.5 -> 1.
    EXPECT_EQ(b, (std::vector<int>{128, 100, 0, 255, 64, 191, 255, 0, 254, 0, 1, 1}));
}

TEST(ImageWriter, RoundTripThroughReadImage) {
    srtest::TempDir dir;
    sr::Image img(3, 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) img.at(x, y) = glm::vec3(x * 50, y * 100, 255 - x * 20) / 255.0f;
    for (const char* name : {"o.png", "o.tif", "o.ppm", "o.img", "o.bmp"}) {
        sr::write_image(dir.file(name), img, {});
        sr::Image back = srtest::read_image(dir.file(name));
        ASSERT_EQ(back.width, 3) << name;
        ASSERT_EQ(back.height, 2) << name;
        for (std::size_t i = 0; i < img.pixels.size(); ++i)
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(back.pixels[i][c], img.pixels[i][c], 1e-6) << name << " " << i;
    }
    // Row 0 is the top of the image.
    EXPECT_EQ(bytes_of(dir.file("o.png"))[3 * 3 + 1], 100);
}

TEST(ImageWriter, ExrKeepsFloatPrecision) {
    srtest::TempDir dir;
    sr::Image img = row({{0.123456789f, 1.0f / 3.0f, 1e-7f}, {2.0f, -1.0f, 0.999999f}});
    sr::write_image(dir.file("o.exr"), img, {});
    auto in = OIIO::ImageInput::open(dir.file("o.exr"));
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::FLOAT);  // not half
    sr::Image back = srtest::read_image(dir.file("o.exr"));
    EXPECT_EQ(back.pixels[0], glm::vec3(0.123456789f, 1.0f / 3.0f, 1e-7f));
    EXPECT_EQ(back.pixels[1], glm::vec3(1.0f, 0.0f, 0.999999f));  // clamped like 8-bit output
}

TEST(ImageWriter, ImgIsBinaryPnm) {
    srtest::TempDir dir;
    sr::Image img = row({{1, 0, 0}, {0, 1, 0}});
    sr::write_image(dir.file("colour.img"), img, {});
    std::string text = srtest::read_text(dir.file("colour.img"));
    EXPECT_EQ(text.substr(0, 2), "P6");
    // The pixels are the last 6 bytes: binary, not ASCII.
    ASSERT_GE(text.size(), 6u);
    EXPECT_EQ(text.substr(text.size() - 6), std::string("\xFF\x00\x00\x00\xFF\x00", 6));
    sr::WriteOptions mono;
    mono.mono = true;
    sr::write_image(dir.file("grey.img"), img, mono);
    text = srtest::read_text(dir.file("grey.img"));
    EXPECT_EQ(text.substr(0, 2), "P5");
    EXPECT_EQ(text.substr(text.size() - 2), std::string("\x36\xB6", 2));  // 54, 182
    // Upper-case extension too.
    sr::write_image(dir.file("UP.IMG"), img, {});
    EXPECT_EQ(srtest::read_text(dir.file("UP.IMG")).substr(0, 2), "P6");
}

TEST(ImageWriter, MonoLuminanceWeights) {
    srtest::TempDir dir;
    sr::Image img = row({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}, {0.5f, 0.25f, 1.0f}});
    sr::WriteOptions mono;
    mono.mono = true;
    sr::write_image(dir.file("m.exr"), img, mono);
    int ch = 0;
    sr::Image back = srtest::read_image(dir.file("m.exr"), &ch);
    EXPECT_EQ(ch, 1);
    EXPECT_NEAR(back.pixels[0].r, 0.2126f, 1e-7);
    EXPECT_NEAR(back.pixels[1].r, 0.7152f, 1e-7);
    EXPECT_NEAR(back.pixels[2].r, 0.0722f, 1e-7);
    EXPECT_NEAR(back.pixels[3].r, 1.0f, 1e-6);
    EXPECT_NEAR(back.pixels[4].r, 0.2126f * 0.5f + 0.7152f * 0.25f + 0.0722f, 1e-7);
    sr::write_image(dir.file("m.png"), img, mono);
    std::vector<int> b = bytes_of(dir.file("m.png"), &ch);
    EXPECT_EQ(ch, 1);
    // 0.2126 -> 54.2; 0.7152 -> 182.4; 0.0722 -> 18.4; 0.1063 + 0.1788 + 0.0722 = 0.3573 -> 91.1
    EXPECT_EQ(b, (std::vector<int>{54, 182, 18, 255, 91}));
}

TEST(ImageWriter, PgmImpliesMono) {
    srtest::TempDir dir;
    sr::write_image(dir.file("g.pgm"), row({{0, 1, 0}}), {});
    int ch = 0;
    EXPECT_EQ(bytes_of(dir.file("g.pgm"), &ch), (std::vector<int>{182}));
    EXPECT_EQ(ch, 1);
    EXPECT_EQ(srtest::read_text(dir.file("g.pgm")).substr(0, 2), "P5");
}

TEST(ImageWriter, GammaEncodesEightBitOnly) {
    srtest::TempDir dir;
    sr::WriteOptions g;
    g.gamma = 2.0;
    sr::write_image(dir.file("g.png"), row({{0.25f, 1.0f, 0.0f}}), g);
    EXPECT_EQ(bytes_of(dir.file("g.png")), (std::vector<int>{128, 255, 0}));  // 0.25^(1/2) = 0.5
    sr::write_image(dir.file("g.exr"), row({{0.25f, 1.0f, 0.0f}}), g);
    EXPECT_EQ(srtest::read_image(dir.file("g.exr")).pixels[0], glm::vec3(0.25f, 1.0f, 0.0f));
}

TEST(ImageWriter, AttributesAreStored) {
    srtest::TempDir dir;
    sr::WriteOptions w;
    w.attributes = {{"Software", "unit test 1.0"}};
    sr::write_image(dir.file("a.png"), row({{0, 0, 0}}), w);
    auto in = OIIO::ImageInput::open(dir.file("a.png"));
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().get_string_attribute("Software"), "unit test 1.0");
}

TEST(ImageWriter, ReplacesAnExistingFile) {
    srtest::TempDir dir;
    dir.write("o.png", "old contents");
    sr::write_image(dir.file("o.png"), row({{0.5f, 0.5f, 0.5f}}), {});
    EXPECT_EQ(bytes_of(dir.file("o.png")), (std::vector<int>{128, 128, 128}));
    EXPECT_EQ(folder_entries(dir.path()), (std::vector<std::string>{"o.png"}));  // no temporary left
}

TEST(ImageWriter, UnknownExtensionFailsAndKeepsTheOldFile) {
    srtest::TempDir dir;
    dir.write("o.xyz", "keep me");
    EXPECT_THROW(sr::write_image(dir.file("o.xyz"), row({{1, 1, 1}}), {}), sr::RuntimeFailure);
    EXPECT_EQ(srtest::read_text(dir.file("o.xyz")), "keep me");
    EXPECT_EQ(folder_entries(dir.path()), (std::vector<std::string>{"o.xyz"}));
}

TEST(ImageWriter, MissingFolderFails) {
    srtest::TempDir dir;
    try {
        sr::write_image(dir.file("no/such/o.png"), row({{1, 1, 1}}), {});
        FAIL() << "no error";
    } catch (const sr::RuntimeFailure& e) {
        EXPECT_EQ(std::string(e.what()), "output folder '" + dir.file("no/such") + "' does not exist");
    }
    EXPECT_TRUE(folder_entries(dir.path()).empty());
}

TEST(ImageWriter, TargetThatIsAFolderFailsCleanly) {
    srtest::TempDir dir;
    std::filesystem::create_directory(dir.file("o.png"));
    dir.write("o.png/inside", "x");
    EXPECT_THROW(sr::write_image(dir.file("o.png"), row({{1, 1, 1}}), {}), sr::RuntimeFailure);
    EXPECT_EQ(folder_entries(dir.path()), (std::vector<std::string>{"o.png"}));  // the temporary is gone
    EXPECT_EQ(srtest::read_text(dir.file("o.png/inside")), "x");
}

// Every format the help texts list really writes (and reads back at its size); the
// lossless ones store exactly round(255 · I).
TEST(ImageWriter, EveryListedFormatWrites) {
    srtest::TempDir dir;
    sr::Image img(3, 2, glm::vec3(0.25f, 0.5f, 0.75f));
    ASSERT_GE(sr::output_formats().size(), 15u);
    for (const sr::OutputFormat& f : sr::output_formats()) {
        const std::string path = dir.file(std::string("a") + f.extension);
        std::string why;
        ASSERT_TRUE(sr::check_output_name(path, why)) << f.extension << ": " << why;
        ASSERT_NO_THROW(sr::write_image(path, img, {})) << f.extension;
        const sr::Image back = sr::read_image(path);
        EXPECT_EQ(back.width, 3) << f.extension;
        EXPECT_EQ(back.height, 2) << f.extension;
        const std::string ext = f.extension;
        if (ext != ".jpg" && ext != ".jpeg" && ext != ".webp" && ext != ".gif" && ext != ".hdr" && ext != ".pgm") {
            const float tol = f.float_samples ? 1e-6f : 0.5f / 255;
            EXPECT_NEAR(back.at(2, 1).r, 64 / 255.0f * !f.float_samples + 0.25f * f.float_samples, tol) << ext;
            EXPECT_NEAR(back.at(2, 1).b, 191 / 255.0f * !f.float_samples + 0.75f * f.float_samples, tol) << ext;
        }
    }
    EXPECT_EQ(folder_entries(dir.path()).size(), sr::output_formats().size());  // no temporary left
}

// PNG and the PNM family are encoded by the programs themselves (no OpenImageIO to load):
// they must store the very bytes OpenImageIO stores for the same intensities — every
// half step between two 8-bit levels, where rounding shows, and values outside [0, 1].
TEST(ImageWriter, OwnEncodersStoreWhatOpenImageIODoes) {
    srtest::TempDir dir;
    sr::Image img(512, 2);
    for (int x = 0; x < 512; ++x) {
        img.at(x, 0) = glm::vec3(x / 510.0f, (x + 0.5f) / 511.0f, 1.0f - x / 509.0f);
        img.at(x, 1) = glm::vec3(x * 0.01f - 2.0f, std::nextafter(x / 510.0f, 1.0f), std::nextafter(x / 510.0f, 0.0f));
    }
    for (const sr::WriteOptions& w : {sr::WriteOptions{}, sr::WriteOptions{true, 1.0, {}}, sr::WriteOptions{false, 2.2, {}}}) {
        sr::write_image(dir.file("ref.tif"), img, w);  // through OpenImageIO
        const std::vector<int> want = bytes_of(dir.file("ref.tif"));
        for (const char* name : {"own.png", "own.ppm", "own.img"}) {
            if (w.mono && std::string(name) != "own.png") continue;
            sr::write_image(dir.file(name), img, w);
            const std::vector<int> got = bytes_of(dir.file(name));
            std::size_t first = 0;
            while (first < got.size() && first < want.size() && got[first] == want[first]) ++first;
            EXPECT_TRUE(got == want) << name << " mono " << w.mono << " gamma " << w.gamma << " first difference at " << first << ": " << (first < got.size() ? got[first] : -1) << " vs " << (first < want.size() ? want[first] : -1);
        }
    }
}

// PNG rows are deflated in bands, one per thread at a time, and joined into the one zlib
// stream a PNG holds: a reader (OpenImageIO's libpng, which checks every CRC and the
// stream's Adler-32) gets every row back, and the file is the same on any thread count.
TEST(ImageWriter, PngInBandsIsOneStreamOnAnyThreadCount) {
    srtest::TempDir dir;
    // Colour rows of 901 bytes: 145 a band, 7 bands, the last of 31 rows; grey rows of 301
    // bytes: 435 a band, 3 bands.
    const int w = 300, h = 901;
    sr::Image img(w, h);
    std::vector<int> want;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int r = (x * 7 + y * 13) % 256, g = y % 256, b = (x * y) % 251;
            img.at(x, y) = glm::vec3(r / 255.0f, g / 255.0f, b / 255.0f);
            want.insert(want.end(), {r, g, b});
        }
    for (bool mono : {false, true}) {
        std::string first;
        for (int threads : {1, 2, 7}) {
            sr::WriteOptions opt;
            opt.mono = mono;
            opt.threads = threads;
            opt.attributes = {{"Software", "unit test"}};
            sr::write_image(dir.file("b.png"), img, opt);
            int channels = 0;
            const std::vector<int> got = bytes_of(dir.file("b.png"), &channels);
            ASSERT_EQ(channels, mono ? 1 : 3);
            if (mono) {
                sr::WriteOptions tif;
                tif.mono = true;
                sr::write_image(dir.file("ref.tif"), img, tif);  // through OpenImageIO
                EXPECT_EQ(got, bytes_of(dir.file("ref.tif")));
            } else {
                EXPECT_EQ(got, want);
            }
            const std::string file = srtest::read_text(dir.file("b.png"));
            std::size_t idat = 0;
            for (std::size_t at = file.find("IDAT"); at != std::string::npos; at = file.find("IDAT", at + 4)) ++idat;
            EXPECT_GE(idat, mono ? 3u : 7u);  // the rows really went in bands
            if (first.empty()) first = file;
            EXPECT_EQ(file, first) << threads << " threads";
        }
    }
}

// Grey output: one channel where the format has a grey form, else three equal ones.
TEST(ImageWriter, MonoWritesOneChannelOrThreeEqualOnes) {
    srtest::TempDir dir;
    sr::WriteOptions w;
    w.mono = true;
    for (const char* name : {"g.png", "g.gif", "g.hdr"}) {
        sr::write_image(dir.file(name), row({{1.0f, 0.0f, 0.0f}}), w);
        int channels = 0;
        const sr::Image back = sr::read_image(dir.file(name), &channels);
        const bool grey = std::string(name) == "g.png";
        if (grey) EXPECT_EQ(channels, 1) << name;
        else EXPECT_GE(channels, 3) << name;  // GIF reads back with alpha
        EXPECT_NEAR(back.at(0, 0).r, 0.2126f, 0.01f) << name;
        EXPECT_EQ(back.at(0, 0).r, back.at(0, 0).g) << name;
    }
}

TEST(ImageWriter, CheckOutputName) {
    srtest::TempDir dir;
    std::string why;
    EXPECT_TRUE(sr::check_output_name(dir.file("a.png"), why));
    EXPECT_TRUE(sr::check_output_name(dir.file("a.img"), why));
    EXPECT_TRUE(sr::check_output_name(dir.file("a.EXR"), why));
    EXPECT_TRUE(sr::check_output_name("relative.png", why));
    EXPECT_FALSE(sr::check_output_name(dir.file("noextension"), why));
    EXPECT_EQ(why, "output '" + dir.file("noextension") + "' has no extension to choose a format by (" +
                       sr::output_format_list() + ")");
    EXPECT_FALSE(sr::check_output_name(dir.file("a.nosuchformat"), why));
    EXPECT_EQ(why, "unknown output format '.nosuchformat' for '" + dir.file("a.nosuchformat") + "' (known: " +
                       sr::output_format_list() + ")");
    EXPECT_FALSE(sr::check_output_name(dir.file("gone/a.png"), why));
    std::filesystem::create_directory(dir.file("d.png"));
    EXPECT_FALSE(sr::check_output_name(dir.file("d.png"), why));
    EXPECT_EQ(why, "cannot write '" + dir.file("d.png") + "': it is a folder");
}

// Encoding runs out of memory (an address-space limit leaves no room for the encoded
// bytes): a RuntimeFailure saying so, no temporary, the old file as it was. In a child
// process, where the limit cannot hurt the other tests.
TEST(ImageWriter, OutOfMemoryWhileEncodingLeavesNothing) {
#if SRTEST_UNDER_SANITIZER
    GTEST_SKIP() << "a sanitizer reserves more address space than an address-space limit allows";
#else
    srtest::TempDir dir;
    dir.write("o.tif", "old");
    sr::write_image(dir.file("warm.png"), row({{0, 0, 0}}), {});  // the module is loaded
    sr::Image img(4000, 4000);
    std::uint32_t state = 12345;
    for (glm::vec3& p : img.pixels) {  // noise: it does not compress
        for (int c = 0; c < 3; ++c) {
            state = state * 1664525u + 1013904223u;
            p[c] = static_cast<float>(state >> 8) / 16777216.0f;
        }
    }
    const std::string target = dir.file("o.tif");
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        ::malloc_trim(0);  // no free heap left over to encode into
        long pages = 0;
        std::ifstream("/proc/self/statm") >> pages;
        const rlim_t used = static_cast<rlim_t>(pages) * static_cast<rlim_t>(::sysconf(_SC_PAGE_SIZE));
        const struct rlimit limit{used + (2u << 20), used + (2u << 20)};  // 2 MiB more: not the ~48 MB encoded
        ::setrlimit(RLIMIT_AS, &limit);
        try {
            sr::write_image(target, img, {});
            ::_exit(10);
        } catch (const sr::RuntimeFailure& e) {
            ::_exit(std::string(e.what()) == "cannot write '" + target + "': out of memory" ? 0 : 11);
        } catch (...) {
            ::_exit(12);
        }
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "10: written anyway, 11: another message, 12: another exception";
    EXPECT_TRUE(srtest::read_text(target) == "old");  // not printed: it may be a whole image
    EXPECT_EQ(folder_entries(dir.path()), (std::vector<std::string>{"o.tif", "warm.png"}));
#endif
}

// Each format's own size limits are known before anything is rendered.
TEST(ImageWriter, CheckOutputSize) {
    std::string why;
    EXPECT_TRUE(sr::check_output_size("a.png", 1, 1'000'000, why));
    EXPECT_FALSE(sr::check_output_size("a.png", 1, 1'048'576, why));
    EXPECT_EQ(why, "a 1x1048576 image is too large for .png (at most 1000000 pixels a side)");
    EXPECT_TRUE(sr::check_output_size("a.jpg", 65'500, 1, why));
    EXPECT_FALSE(sr::check_output_size("a.jpg", 65'501, 1, why));
    EXPECT_FALSE(sr::check_output_size("a.webp", 16'384, 1, why));
    EXPECT_FALSE(sr::check_output_size("a.tif", 40'000, 40'000, why));
    EXPECT_TRUE(sr::check_output_size("a.exr", 40'000, 40'000, why));
}

}  // namespace

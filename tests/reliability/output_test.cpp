// Output that survives what happens outside the program: a disk that fills up, a file-size
// limit, a signal while the image is written. Each time a pre-existing output stays as it
// was and no temporary file is left, with exit status 1 and one message.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "support/test_support.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;

/// A wall filling the view, rendered with Phong shading and a light near it: a smooth
/// gradient, so that an image of it does not compress to nothing and its encoding takes a
/// while at large sizes.
const char* const kWall = "define wall V1 -100 -100 0; V2 100 -100 0; V3 100 100 0; V4 -100 100 0;\n"
                          "  P white V1 V2 V3 V4; defend;\n";
const char* const kUser = "eye 0 0 10\nlook 0 0 0\nfov 90\nsize 800 800\nlight 3 2 1 1\nambient 0.1\n";

std::vector<std::string> entries(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

/// A 64 KiB tmpfs, mounted for one test (root only).
class SmallDisk {
public:
    SmallDisk() {
        if (::geteuid() != 0) return;
        if (::mount("tmpfs", dir_.path().c_str(), "tmpfs", 0, "size=64k") == 0) mounted_ = true;
    }
    ~SmallDisk() {
        if (mounted_) ::umount(dir_.path().c_str());
    }
    bool mounted() const { return mounted_; }
    const std::string& path() const { return dir_.path(); }

private:
    srtest::TempDir dir_;
    bool mounted_ = false;
};

struct Case {
    const char* program;
    const char* extension;
};

class FullDisk : public ::testing::TestWithParam<Case> {};

// The disk fills up while the image is written: exit 1 with the reason, the old image as
// it was, no temporary (PNG used to be left truncated with exit 0; JPEG ended the process
// from inside libjpeg).
TEST_P(FullDisk, KeepsTheOldImage) {
    SmallDisk disk;
    if (!disk.mounted()) GTEST_SKIP() << "needs root to mount a 64 KiB tmpfs";
    srtest::TempDir in;
    const std::string obj = in.write("wall.obj", kWall), user = in.write("user.txt", kUser);
    const std::string out = disk.path() + "/old" + GetParam().extension;
    {
        std::ofstream(out) << "the old image";
    }
    const srtest::RunResult r = srtest::run_program(GetParam().program, obj + " " + user + " -o " + out + " --quiet --size 2000 2000" +
                                                    (GetParam().program == std::string("softgra") ? " --shading phong --aa none" : ""));
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(r.err, std::string(GetParam().program) + ": error: cannot write '" + out + "': No space left on device\n");
    EXPECT_TRUE(srtest::read_text(out) == "the old image");  // not printed: it may be a whole image
    EXPECT_EQ(entries(disk.path()), (std::vector<std::string>{std::string("old") + GetParam().extension}));
}

INSTANTIATE_TEST_SUITE_P(Formats, FullDisk,
                         ::testing::Values(Case{"softgra", ".png"}, Case{"raca", ".png"}, Case{"softgra", ".jpg"},
                                           Case{"softgra", ".tif"}, Case{"softgra", ".exr"}, Case{"raca", ".img"},
                                           Case{"softgra", ".bmp"}),
                         [](const auto& info) {
                             return std::string(info.param.program) + "_" + (info.param.extension + 1);
                         });

// The same through a file-size limit (`ulimit -f`), which needs no root: the write fails
// with EFBIG instead of the program dying of SIGXFSZ with its temporary left behind.
TEST(FileSizeLimit, KeepsTheOldImageInEveryFormat) {
    srtest::TempDir dir;
    const std::string obj = dir.write("wall.obj", kWall), user = dir.write("user.txt", kUser);
    for (const char* ext : {".png", ".jpg", ".tif", ".exr", ".img", ".hdr", ".gif"}) {
        const std::string out = dir.write(std::string("old") + ext, "the old image");
        const srtest::RunResult r = srtest::run_command("ulimit -f 16; exec " + srtest::program_path("softgra") + " " +
                                                        obj + " " + user + " -o " + out + " --quiet --shading phong");
        EXPECT_EQ(r.status, 1) << ext << ": " << r.err;
        EXPECT_EQ(r.err, "softgra: error: cannot write '" + out + "': File too large\n") << ext;
        EXPECT_TRUE(srtest::read_text(out) == "the old image") << ext;
    }
    EXPECT_EQ(entries(dir.path()).size(), 2u + 7u);  // the inputs and the old images only
}

/// Starts a program with `args`, its output thrown away; returns its process id.
pid_t start(const std::string& program, const std::vector<std::string>& args) {
    std::vector<std::string> argv{srtest::program_path(program)};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> raw;
    for (std::string& a : argv) raw.push_back(a.data());
    raw.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    pid_t pid = -1;
    if (posix_spawn(&pid, raw[0], &actions, nullptr, raw.data(), environ) != 0) pid = -1;
    posix_spawn_file_actions_destroy(&actions);
    return pid;
}

class SignalWhileWriting : public ::testing::TestWithParam<int> {};

// SIGINT or SIGTERM while the image is encoded and written: the program ends by that
// signal, the temporary is removed, the old image is as it was.
TEST_P(SignalWhileWriting, LeavesTheOldImageAndNoTemporary) {
    srtest::TempDir dir;
    const std::string obj = dir.write("wall.obj", kWall);
    const std::string user = dir.write("user.txt", "eye 0 0 10\nlook 0 0 0\nfov 90\nlight 3 2 1 1\n");
    const std::string out = dir.write("old.png", "the old image");
    // Big enough that encoding takes a good part of a second; caught as soon as the
    // temporary appears. A run that ends before it was seen is tried again larger.
    bool signalled = false;
    for (int side = 6000; side <= 12000 && !signalled; side += 3000) {
        const pid_t pid = start("softgra", {obj, user, "-o", out, "--aa", "none", "--shading", "phong", "--quiet", "--size",
                                            std::to_string(side), std::to_string(side)});
        ASSERT_GT(pid, 0);
        int status = 0;
        for (;;) {
            bool temporary = false;
            for (const std::string& name : entries(dir.path())) temporary = temporary || name.rfind(".old.tmp", 0) == 0;
            if (temporary) {
                ::kill(pid, GetParam());
                signalled = true;
                break;
            }
            if (::waitpid(pid, &status, WNOHANG) == pid) break;  // done before it was seen
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
        if (!signalled) continue;
        ASSERT_EQ(::waitpid(pid, &status, 0), pid);
        EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == GetParam()) << "status " << status;
    }
    ASSERT_TRUE(signalled) << "the temporary was never seen";
    EXPECT_TRUE(srtest::read_text(out) == "the old image");  // not printed: it may be a whole image
    EXPECT_EQ(entries(dir.path()), (std::vector<std::string>{"old.png", "user.txt", "wall.obj"}));
}

INSTANTIATE_TEST_SUITE_P(Signals, SignalWhileWriting, ::testing::Values(SIGINT, SIGTERM),
                         [](const auto& info) { return std::string(info.param == SIGINT ? "SIGINT" : "SIGTERM"); });

}  // namespace

namespace {

// Limits known before rendering: a size the output format cannot store (PNG's libpng takes
// at most 1,000,000 pixels a side; it used to fail after the render with five lines of
// libpng), and a size the process's memory limit cannot hold (the limit used to be the
// physical memory only). Exit status 1, located at the user file's `size`.
TEST(LimitsUpFront, FormatAndMemory) {
    srtest::TempDir dir;
    const std::string obj = dir.write("wall.obj", kWall);
    const std::string tall = dir.write("tall.txt", "eye 0 0 10\nlook 0 0 0\nsize 1 1048576\n");
    const srtest::RunResult png = srtest::run_program("softgra", obj + " " + tall + " -o " + dir.file("x.png"));
    EXPECT_EQ(png.status, 1);
    EXPECT_EQ(png.err, tall + ":3:1: error: a 1x1048576 image is too large for .png (at most 1000000 pixels a side)\n");
    const srtest::RunResult jpg = srtest::run_program("raca", obj + " " + tall + " -o " + dir.file("x.jpg") +
                                                                  " --size 70000 10");
    EXPECT_EQ(jpg.status, 1);
    EXPECT_EQ(jpg.err, "raca: error: a 70000x10 image is too large for .jpg (at most 65500 pixels a side)\n");
#if SRTEST_UNDER_SANITIZER
    GTEST_SKIP() << "a sanitizer reserves more address space than an address-space limit allows";
#else
    const std::string big = dir.write("big.txt", "eye 0 0 10\nlook 0 0 0\nsize 12000 12000\n");
    for (const char* program : {"softgra", "raca"}) {
        const srtest::RunResult r = srtest::run_command("ulimit -v 3000000; exec " + srtest::program_path(program) + " " +
                                                        obj + " " + big + " -o " + dir.file("x.png"));
        EXPECT_EQ(r.status, 1) << program;  // softgra used to die of SIGFPE inside OpenImageIO
        EXPECT_EQ(r.err, big + ":3:1: error: image size 12000x12000 is too large for this machine's memory\n") << program;
    }
#endif
    EXPECT_EQ(entries(dir.path()), (std::vector<std::string>{"big.txt", "tall.txt", "wall.obj"}));
}

}  // namespace

namespace {

// What a program prints to stdout that cannot be written (a full disk: /dev/full) is a
// failure like any lost output: exit 1 and one line (they used to exit 0). Nothing lost,
// nothing said: lint with no warning writes nothing there.
TEST(StdoutLost, EveryProgramSaysSo) {
    if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
    srtest::TempDir dir;
    const std::string obj = dir.write("wall.obj", kWall);
    const std::string user = dir.write("u.txt", "eye 0 0 10\nlook 0 0 0\nsize 16 16\n");
    struct Run {
        const char* program;
        std::string args;
    };
    const Run runs[] = {{"raca", obj + " " + user + " -o " + dir.file("r.png") + " --stats"},
                        {"softgra", obj + " " + user + " -o " + dir.file("s.png") + " --stats"},
                        {"softgra", "--help"},
                        {"lint", "--version"},
                        {"compare-renderers", obj + " " + user + " --runs 1"},
                        {"sphere", "1"}};
    for (const Run& r : runs) {
        const srtest::RunResult got =
            srtest::run_command(srtest::program_path(r.program) + " " + r.args + " > /dev/full");
        EXPECT_EQ(got.status, 1) << r.program << " " << r.args;
        EXPECT_NE(got.err.find("cannot write"), std::string::npos) << r.program << ": " << got.err;
        EXPECT_NE(got.err.find("stdout"), std::string::npos) << r.program << ": " << got.err;
    }
    const srtest::RunResult quiet = srtest::run_command(srtest::program_path("lint") + " " + obj + " > /dev/full");
    EXPECT_EQ(quiet.status, 0) << quiet.err;
}

}  // namespace

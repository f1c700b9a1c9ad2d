// User files (docs/user-file.md): defaults, every key, lights, layout; every malformed line refused
// with its exact `FILE:LINE:COL: error:` headline, through the library and through softgra.
// Also the camera built from a user file.
#include <cmath>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "scene_test_util.h"
#include "sr/geometry/camera.h"

namespace {

using scenetest::expect_softgra_input_error;
using scenetest::kGoodObject;
using scenetest::user_error;
using srtest::user_from_text;

void expect_near(const glm::dvec3& got, const glm::dvec3& want, double tol = 1e-12) {
    EXPECT_NEAR(got.x, want.x, tol);
    EXPECT_NEAR(got.y, want.y, tol);
    EXPECT_NEAR(got.z, want.z, tol);
}

TEST(UserFile, Defaults) {
    sr::UserSettings u = user_from_text("eye 0 0 5\nlook 0 0 0\n");
    EXPECT_EQ(u.eye, glm::dvec3(0, 0, 5));
    EXPECT_EQ(u.forward, glm::dvec3(0, 0, -1));
    EXPECT_EQ(u.up, glm::dvec3(0, 1, 0));
    EXPECT_EQ(u.fov, 45.0);
    EXPECT_EQ(u.width, 640);
    EXPECT_EQ(u.height, 480);
    EXPECT_EQ(u.ambient, 0.1);
    EXPECT_EQ(u.kd, 0.7);
    EXPECT_EQ(u.ks, 0.3);
    EXPECT_EQ(u.gloss, 10.0);
    EXPECT_EQ(u.shadow, 0.5);
    EXPECT_EQ(u.background, glm::vec3(0.0f));
    EXPECT_TRUE(u.lights.empty());
    EXPECT_FALSE(u.crease.has_value());  // the paper's rule
}

TEST(UserFile, EveryKey) {
    sr::UserSettings u = user_from_text(
        "// all keys, in no particular order\n"
        "background #FF8000\n"
        "crease 30\n"
        "gloss 0\n"
        "shadow 0\n"
        "  ks 0\n"
        "kd 1.5\n"
        "ambient 0\n"
        "light 1 2 3 0.5 red\n"
        "size 1 2\n"
        "fov 179.5\n"
        "up 0 0 2\n"
        "look 1 0 0\n"
        "eye 0 0 0\n");
    EXPECT_EQ(u.background, glm::vec3(1.0f, 128 / 255.0f, 0.0f));
    EXPECT_EQ(u.crease, 30.0);
    EXPECT_EQ(u.gloss, 0.0);
    EXPECT_EQ(u.shadow, 0.0);
    EXPECT_EQ(u.ks, 0.0);
    EXPECT_EQ(u.kd, 1.5);
    EXPECT_EQ(u.ambient, 0.0);
    EXPECT_EQ(u.width, 1);
    EXPECT_EQ(u.height, 2);
    EXPECT_EQ(u.fov, 179.5);
    EXPECT_EQ(u.up, glm::dvec3(0, 0, 1));  // made unit
    EXPECT_EQ(u.forward, glm::dvec3(1, 0, 0));
    ASSERT_EQ(u.lights.size(), 1u);
}

TEST(UserFile, LightsWithAndWithoutColour) {
    sr::UserSettings u = user_from_text("eye 0 0 5\nlook 0 0 0\n"
                                        "light 1 2 3 0.75\n"
                                        "light -1 -2 -3 2 #336699 // a comment\n"
                                        "light 0 9 0 0 blue\n");
    ASSERT_EQ(u.lights.size(), 3u);
    EXPECT_EQ(u.lights[0].position, glm::dvec3(1, 2, 3));
    EXPECT_EQ(u.lights[0].intensity, 0.75);
    EXPECT_EQ(u.lights[0].color, glm::vec3(1.0f));
    EXPECT_EQ(u.lights[1].position, glm::dvec3(-1, -2, -3));
    EXPECT_EQ(u.lights[1].intensity, 2.0);
    EXPECT_EQ(u.lights[1].color, glm::vec3(0x33, 0x66, 0x99) / 255.0f);
    EXPECT_EQ(u.lights[2].intensity, 0.0);
    EXPECT_EQ(u.lights[2].color, glm::vec3(0, 0, 1));
}

TEST(UserFile, DirInsteadOfLookIsNormalized) {
    sr::UserSettings u = user_from_text("eye 1 2 3\ndir 0 -3 4\n");
    expect_near(u.forward, {0, -0.6, 0.8});
}

TEST(UserFile, LookGivesTheDirectionFromTheEye) {
    sr::UserSettings u = user_from_text("eye 1 1 1\nlook 1 4 5\n");
    expect_near(u.forward, {0, 0.6, 0.8});
}

TEST(UserFile, LayoutCrlfBomCommentsBlankLines) {
    sr::UserSettings u = user_from_text("\xEF\xBB\xBF// view\r\n\r\n  eye 0 0 5 // eye\r\n\tlook 0 0 0\r\n\r\nfov 30\r\n");
    EXPECT_EQ(u.eye, glm::dvec3(0, 0, 5));
    EXPECT_EQ(u.fov, 30.0);
    // No line end at the end of the file.
    EXPECT_EQ(user_from_text("eye 0 0 5\nlook 0 0 0\nsize 10 20").height, 20);
}

TEST(UserFile, ReadFromDisk) {
    srtest::TempDir dir;
    std::string p = dir.write("u.txt", "eye 0 0 5\nlook 0 0 0\nsize 32 16\n");
    EXPECT_EQ(sr::parse_user_file(p).width, 32);
    try {
        sr::parse_user_file(dir.file("none.txt"));
        FAIL();
    } catch (const sr::InputError& e) {
        EXPECT_EQ(e.headline(), dir.file("none.txt") + ":1:1: error: cannot open file: No such file or directory");
    }
}

// --- malformed user files ---

#define EL "eye 0 0 10\nlook 0 0 0\n"  // two good lines; the case's own line is line 3

#define USER_ERROR(Name, text, where_what)                                                         \
    TEST(UserFile, Name) { EXPECT_EQ(user_error(text), std::string("user.txt:") + (where_what)); } \
    TEST(ProgramUserErrors, Name) {                                                                \
        expect_softgra_input_error(kGoodObject, text, std::string("{user}:") + (where_what));      \
    }

USER_ERROR(UnknownKey, EL "zoom 2\n", "3:1: error: unknown key 'zoom'")
USER_ERROR(KeysAreLowerCase, "EYE 0 0 10\nlook 0 0 0\n", "1:1: error: unknown key 'EYE' (did you mean 'eye'?)")
USER_ERROR(KeyIsAString, "\"eye\" 0 0 10\n", "1:1: error: expected a key, found 'eye'")
USER_ERROR(DuplicateKey, "eye 0 0 10\nfov 30\nlook 0 0 0\n  fov 40\n", "4:3: error: 'fov' given twice (first on line 2)")
USER_ERROR(DuplicateEye, EL "eye 1 1 1\n", "3:1: error: 'eye' given twice (first on line 1)")
USER_ERROR(LookAndDir, EL "dir 0 0 -1\n", "3:1: error: give either 'look' or 'dir', not both")
USER_ERROR(DirAndLook, "eye 0 0 10\ndir 0 0 -1\n look 0 0 0\n", "3:2: error: give either 'look' or 'dir', not both")
USER_ERROR(MissingEye, "look 0 0 0\nfov 30\n", "1:1: error: missing key 'eye'")
USER_ERROR(MissingLook, "fov 30\neye 0 0 10\n", "1:1: error: missing key 'look' (or 'dir')")
USER_ERROR(EmptyUserFile, "", "1:1: error: missing key 'eye'")

// A missing key has no line to show: the first line's echo and caret pointed at another key.
TEST(ProgramUserErrors, AMissingKeyEchoesNoLine) {
    srtest::TempDir dir;
    const std::string obj = dir.write("scene.obj", kGoodObject), user = dir.write("user.txt", "look 0 0 0\nfov 30\n");
    const srtest::RunResult r = srtest::run_program("softgra", obj + " " + user + " -o " + dir.file("o.png"));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, user + ":1:1: error: missing key 'eye'\n");
}
USER_ERROR(EyeEqualsLook, "eye 1 2 3\nfov 30\nlook 1 2 3\n", "3:1: error: degenerate camera: 'look' equals 'eye'")
USER_ERROR(ZeroDir, "eye 1 2 3\ndir 0 0 0\n", "2:1: error: degenerate camera: 'dir' is zero")
USER_ERROR(UpParallelToView, EL "up 0 0 -2\n", "3:1: error: degenerate camera: 'up' is parallel to the viewing direction")
// Without an 'up', at the line whose direction meets the default (it was at 1:1).
USER_ERROR(DefaultUpParallelToView, "eye 0 10 0\nlook 0 0 0\n",
           "2:1: error: degenerate camera: 'look' - 'eye' is parallel to the default 'up' (0 1 0): give an 'up'")
USER_ERROR(DefaultUpParallelToDir, "eye 0 3 7\nfov 40\ndir 0 1 0\n",
           "3:1: error: degenerate camera: 'dir' is parallel to the default 'up' (0 1 0): give an 'up'")
USER_ERROR(ZeroUp, EL " up 0 0 0\n", "3:2: error: degenerate camera: 'up' is zero")
USER_ERROR(FovZero, EL "fov 0\n", "3:5: error: fov must lie strictly between 0 and 180 degrees, found 0")
USER_ERROR(Fov180, EL "fov 180\n", "3:5: error: fov must lie strictly between 0 and 180 degrees, found 180")
USER_ERROR(FovNegative, EL "fov  -10\n", "3:6: error: fov must lie strictly between 0 and 180 degrees, found -10")
USER_ERROR(NegativeKd, EL "kd -0.1\n", "3:4: error: 'kd' must not be negative, found -0.1")
USER_ERROR(NegativeKs, EL "ks -1\n", "3:4: error: 'ks' must not be negative, found -1")
USER_ERROR(NegativeAmbient, EL "ambient -0.5\n", "3:9: error: 'ambient' must not be negative, found -0.5")
USER_ERROR(NegativeGloss, EL "gloss -2\n", "3:7: error: 'gloss' must not be negative, found -2")
USER_ERROR(ShadowOne, EL "shadow 1\n", "3:8: error: shadow factor must lie in [0, 1), found 1")
USER_ERROR(ShadowNegative, EL "shadow -0.1\n", "3:8: error: shadow factor must lie in [0, 1), found -0.1")
USER_ERROR(CreaseNegative, EL "crease -1\n", "3:8: error: crease angle must lie in (0, 180] degrees, found -1")
USER_ERROR(CreaseZero, EL "crease 0\n", "3:8: error: crease angle must lie in (0, 180] degrees, found 0")
USER_ERROR(CreaseAbove180, EL "crease 180.5\n", "3:8: error: crease angle must lie in (0, 180] degrees, found 180.5")
USER_ERROR(CreaseNan, EL "crease nan\n", "3:8: error: bad number 'nan'")
USER_ERROR(CreaseMissingValue, EL "crease\n", "3:7: error: 'crease' needs an angle in degrees")
USER_ERROR(CreaseOtherName, EL "autosmooth 30\n", "3:1: error: unknown key 'autosmooth' (did you mean 'crease'?)")
USER_ERROR(SizeZero, EL "size 0 480\n", "3:6: error: integer '0' out of range [1, 1048576]")
USER_ERROR(SizeHeightZero, EL "size 640 0\n", "3:10: error: integer '0' out of range [1, 1048576]")
USER_ERROR(SizeNegative, EL "size -640 480\n", "3:6: error: integer '-640' out of range [1, 1048576]")
USER_ERROR(SizeTooLargeInteger, EL "size 1048577 2\n", "3:6: error: integer '1048577' out of range [1, 1048576]")
USER_ERROR(SizeNotAnInteger, EL "size 640.5 480\n", "3:6: error: expected an integer, found '640.5'")
USER_ERROR(SizeMissingHeight, EL "size 640\n", "3:9: error: 'size' needs a width and a height")
USER_ERROR(EyeMissingValue, "eye 0 0\nlook 0 0 0\n", "1:8: error: 'eye' needs 3 numbers")
USER_ERROR(EyeMissingValueAtEndOfFile, "look 0 0 0\neye 0 0", "2:8: error: 'eye' needs 3 numbers")
USER_ERROR(FovMissingValue, EL "fov\n", "3:4: error: 'fov' needs an angle in degrees")
USER_ERROR(ExtraValue, EL "fov 45 50\n", "3:8: error: too many values for 'fov': unexpected '50'")
USER_ERROR(ExtraValueOnEye, "eye 0 0 10 1\nlook 0 0 0\n", "1:12: error: too many values for 'eye': unexpected '1'")
USER_ERROR(SemicolonIsAnExtraValue, "eye 0 0 10;\nlook 0 0 0\n", "1:11: error: too many values for 'eye': unexpected ';'")
USER_ERROR(BadNumber, EL "fov wide\n", "3:5: error: bad number 'wide'")
USER_ERROR(NanInEye, "eye nan 0 0\nlook 0 0 0\n", "1:5: error: bad number 'nan'")
USER_ERROR(OverflowInLook, "eye 0 0 0\nlook 0 0 1e400\n", "2:10: error: number '1e400' is beyond what a double holds")
USER_ERROR(LightMissingIntensity, EL "light 1 2 3\n", "3:12: error: 'light' needs an intensity")
USER_ERROR(LightNegativeIntensity, EL "light 1 2 3 -1\n", "3:13: error: 'light' must not be negative, found -1")
USER_ERROR(LightBadColour, EL "light 1 2 3 1 bright\n",
           "3:15: error: expected a colour (a name or #RRGGBB), found 'bright'")
USER_ERROR(LightExtraValue, EL "light 1 2 3 1 red 5\n", "3:19: error: too many values for 'light': unexpected '5'")
USER_ERROR(BackgroundBadColour, EL "background #12\n", "3:12: error: expected a colour (a name or #RRGGBB), found '#12'")
USER_ERROR(BackgroundMisspeltColour, EL "background gren\n",
           "3:12: error: expected a colour (a name or #RRGGBB), found 'gren' (did you mean 'green'?)")
USER_ERROR(BackgroundMissingColour, EL "background\n", "3:11: error: 'background' needs a colour")
USER_ERROR(CrlfUserFilePositions, "eye 0 0 10\r\nlook 0 0 0\r\nkd  -1\r\n", "3:5: error: 'kd' must not be negative, found -1")

#undef USER_ERROR

// Not bad input but more than the machine holds: exit status 1, the message still located
// at the `size` that asked for it.
TEST(ProgramUserErrors, SizeTooLargeForMemory) {
    srtest::TempDir dir;
    const std::string obj = dir.write("scene.obj", kGoodObject);
    const std::string user = dir.write("user.txt", EL "size 1048576 1048576\n");
    srtest::RunResult r = srtest::run_program("softgra", obj + " " + user + " -o " + dir.file("out.png") + " --quiet");
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(scenetest::first_line(r.err), user + ":3:1: error: image size 1048576x1048576 is too large for this machine's memory");
    EXPECT_FALSE(srtest::file_exists(dir.file("out.png")));
}

TEST(ProgramUserErrors, UserFileErrorComesBeforeObjectFileError) {
    // Both files are bad: the user file is read first.
    expect_softgra_input_error("nonsense", EL "zoom 2\n", "{user}:3:1: error: unknown key 'zoom'");
}

TEST(ProgramUserErrors, MissingUserFile) {
    srtest::TempDir dir;
    std::string obj = dir.write("s.obj", kGoodObject);
    srtest::RunResult r = srtest::run_program("softgra", obj + " " + dir.file("u.txt") + " -o " + dir.file("o.png"));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(scenetest::first_line(r.err), dir.file("u.txt") + ":1:1: error: cannot open file: No such file or directory");
    EXPECT_FALSE(srtest::file_exists(dir.file("o.png")));
}

// --- the camera of docs/user-file.md ---

TEST(Camera, BasisFromLookAndUp) {
    sr::UserSettings u = user_from_text("eye 0 0 5\nlook 0 0 0\nup 0 3 0.5\nsize 200 100\nfov 90\n");
    sr::Camera c(u, u.width, u.height);
    expect_near(c.forward(), {0, 0, -1});
    expect_near(c.right(), {1, 0, 0});  // F x up
    expect_near(c.up(), {0, 1, 0});     // R x F: the part of `up` across F
    EXPECT_NEAR(c.scale(), 50.0, 1e-12);  // (H/2) / tan(fov/2)
}

TEST(Camera, FovSpansTheImageHeight) {
    sr::UserSettings u = user_from_text("eye 1 2 3\ndir 0 0 -1\nsize 64 48\nfov 60\n");
    sr::Camera c(u, u.width, u.height);
    // The ray through the image centre is the viewing direction; through the middle of
    // the top edge it is fov/2 above it.
    sr::Ray mid = c.ray(32, 24), top = c.ray(32, 0), left = c.ray(0, 24);
    EXPECT_EQ(mid.origin, glm::dvec3(1, 2, 3));
    expect_near(glm::normalize(mid.direction), {0, 0, -1});
    double up_angle = std::atan2(glm::normalize(top.direction).y, -glm::normalize(top.direction).z);
    EXPECT_NEAR(up_angle, M_PI / 6, 1e-12);
    // Square pixels: 32 pixels left of the centre the ray leans by atan(32 / scale).
    EXPECT_NEAR(left.direction.x, -32 / c.scale(), 1e-12);
    EXPECT_LT(left.direction.x, 0);  // column 0 is on the left
}

TEST(Camera, ProjectionInvertsTheRay) {
    sr::UserSettings u = user_from_text("eye 3 1 4\nlook -1 0 2\nup 0.2 1 0\nsize 640 480\nfov 45\n");
    sr::Camera c(u, u.width, u.height);
    sr::Ray r = c.ray(100.25, 400.5);
    glm::dvec3 p = r.origin + 7.0 * r.direction;
    glm::dvec2 back = c.to_image(c.to_camera(p));
    EXPECT_NEAR(back.x, 100.25, 1e-9);
    EXPECT_NEAR(back.y, 400.5, 1e-9);
    EXPECT_NEAR(c.to_camera(p).z, 7.0, 1e-9);
}

}  // namespace

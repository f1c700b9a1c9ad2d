// What users of command-line renderers expect: --stats in key: value and JSON form,
// a progress line only on a terminal, metadata that says how an image was made.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <map>
#include <sstream>

#include "support/test_support.h"

namespace {

const char* kCube = R"(define cube
  V1 0 0 0; V2 1 0 0; V3 1 1 0; V4 0 1 0; V5 0 0 1; V6 1 0 1; V7 1 1 1; V8 0 1 1;
  P red V5 V6 V7 V8; P red V2 V1 V4 V3; P green V6 V2 V3 V7; P green V1 V5 V8 V4;
  P blue V8 V7 V3 V4; P blue V1 V2 V6 V5;
defend;
define scene
  call cube translate -0.5 -0.5 -0.5 rotate y 30;
defend;
)";
const char* kUser = "eye 0 1 4\nlook 0 0 0\nsize 64 48\nlight 2 3 4 0.8\n";

std::map<std::string, std::string> parse_stats(const std::string& out) {
    std::map<std::string, std::string> kv;
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);) {
        auto colon = line.find(": ");
        EXPECT_NE(colon, std::string::npos) << "not a key: value line: " << line;
        if (colon != std::string::npos) kv[line.substr(0, colon)] = line.substr(colon + 2);
    }
    return kv;
}

std::string attribute(const std::string& image, const std::string& name) {
    auto in = OIIO::ImageInput::open(image);
    if (!in) return "<unreadable>";
    return in->spec().get_string_attribute(name);
}

TEST(Conventions, StatsAreKeyValueLines) {
    srtest::TempDir d;
    const std::string obj = d.write("s.obj", kCube), user = d.write("u.txt", kUser);
    for (const char* prog : {"softgra", "raca"}) {
        srtest::RunResult r = srtest::run_program(prog, obj + " " + user + " -o " + d.file("o.png") + " --stats");
        ASSERT_EQ(r.status, 0) << r.err;
        auto kv = parse_stats(r.out);
        EXPECT_EQ(kv["polygons"], "6") << prog;
        EXPECT_EQ(kv["width"], "64");
        EXPECT_EQ(kv["height"], "48");
        EXPECT_TRUE(kv.count("time.total")) << prog;
    }
    srtest::RunResult r = srtest::run_program("raca", obj + " " + user + " -o " + d.file("o.png") + " --stats --aa none");
    // --aa none casts exactly one primary ray per pixel.
    EXPECT_EQ(parse_stats(r.out)["raca.rays.primary"], std::to_string(64 * 48));
}

TEST(Conventions, StatsJsonHoldsTheSameValues) {
    srtest::TempDir d;
    const std::string obj = d.write("s.obj", kCube), user = d.write("u.txt", kUser);
    srtest::RunResult r = srtest::run_program(
        "softgra", obj + " " + user + " -o " + d.file("o.png") + " --stats --stats-json " + d.file("s.json"));
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string json = srtest::read_text(d.file("s.json"));
    ASSERT_FALSE(json.empty());
    EXPECT_EQ(json.front(), '{');
    EXPECT_EQ(json[json.find_last_not_of("\n")], '}');
    for (const auto& [k, v] : parse_stats(r.out)) {
        const bool text = k.rfind("hash.", 0) == 0 || k.rfind("scene.", 0) == 0;
        const std::string expect = "\"" + k + "\": " + (text ? "\"" + v + "\"" : v);
        EXPECT_NE(json.find(expect), std::string::npos) << expect << "\n" << json;
    }
}

TEST(Conventions, ProgressOnlyOnATerminalAndNotWhenQuiet) {
    srtest::TempDir d;
    const std::string obj = d.write("s.obj", kCube), user = d.write("u.txt", kUser);
    const std::string args = obj + " " + user + " -o " + d.file("o.png");
    // Not a terminal: nothing on stderr.
    srtest::RunResult plain = srtest::run_program("raca", args);
    ASSERT_EQ(plain.status, 0);
    EXPECT_EQ(plain.err, "");
    // A pseudo-terminal through script(1): a percentage, elapsed and time left.
    const std::string cmd = "script -qec '" + srtest::program_path("raca") + " " + args + "' /dev/null";
    srtest::RunResult tty = srtest::run_command(cmd);
    ASSERT_EQ(tty.status, 0) << tty.err;
    EXPECT_NE(tty.out.find("100.0%"), std::string::npos) << tty.out;
    EXPECT_NE(tty.out.find("elapsed"), std::string::npos);
    const std::string quiet_cmd = "script -qec '" + srtest::program_path("raca") + " " + args + " --quiet' /dev/null";
    srtest::RunResult quiet = srtest::run_command(quiet_cmd);
    ASSERT_EQ(quiet.status, 0);
    EXPECT_EQ(quiet.out.find('%'), std::string::npos) << quiet.out;
}

TEST(Conventions, ImagesSayHowTheyWereMade) {
    srtest::TempDir d;
    const std::string obj = d.write("s.obj", kCube), user = d.write("u.txt", kUser);
    ASSERT_EQ(srtest::run_program("raca", obj + " " + user + " -o " + d.file("a.png") + " --aa corners").status, 0);
    EXPECT_EQ(attribute(d.file("a.png"), "Software"), "raca " SR_VERSION);
    EXPECT_NE(attribute(d.file("a.png"), "sr:Options").find("--aa corners"), std::string::npos);
    EXPECT_FALSE(attribute(d.file("a.png"), "sr:RenderSeconds").empty());
    ASSERT_EQ(srtest::run_program("softgra", obj + " " + user + " -o " + d.file("b.exr")).status, 0);
    EXPECT_EQ(attribute(d.file("b.exr"), "Software"), "softgra " SR_VERSION);

    // The same flattened scene written another way has the same scene hash; other
    // options give another settings hash.
    d.write("part.obj", std::string(kCube).substr(0, std::string(kCube).find("define scene")));
    const std::string other = d.write("other.obj", "include \"part.obj\";\ndefine scene\n  call cube translate -0.5 -0.5 -0.5 rotate y 30;\ndefend;\n");
    ASSERT_EQ(srtest::run_program("raca", other + " " + user + " -o " + d.file("c.png") + " --aa none").status, 0);
    EXPECT_EQ(attribute(d.file("a.png"), "sr:SceneHash"), attribute(d.file("c.png"), "sr:SceneHash"));
    EXPECT_EQ(attribute(d.file("a.png"), "sr:SceneHash").size(), 16u);
    EXPECT_NE(attribute(d.file("a.png"), "sr:SettingsHash"), attribute(d.file("c.png"), "sr:SettingsHash"));
    const std::string moved = d.write("moved.obj", "include \"part.obj\";\ndefine scene\n  call cube translate -0.5 -0.5 -0.4 rotate y 30;\ndefend;\n");
    ASSERT_EQ(srtest::run_program("raca", moved + " " + user + " -o " + d.file("e.png") + " --aa corners").status, 0);
    EXPECT_NE(attribute(d.file("a.png"), "sr:SceneHash"), attribute(d.file("e.png"), "sr:SceneHash"));
}

TEST(Conventions, HelpAndVersion) {
    for (const char* prog : {"softgra", "raca"}) {
        srtest::RunResult h = srtest::run_program(prog, "--help");
        EXPECT_EQ(h.status, 0);
        EXPECT_NE(h.out.find("Usage: "), std::string::npos);
        EXPECT_NE(h.out.find("Rendering:"), std::string::npos) << "options are grouped";
        EXPECT_NE(h.out.find("Output:"), std::string::npos) << "options are grouped";
        srtest::RunResult v = srtest::run_program(prog, "--version");
        EXPECT_EQ(v.status, 0);
        EXPECT_EQ(v.out, std::string(prog) + " " SR_VERSION "\n");
    }
}

}  // namespace

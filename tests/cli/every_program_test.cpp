// One command-line convention for every program (docs/cli.md), and hints that say how to
// fix a mistake. Each table row runs one program; the rows are grouped per concern so that
// the suite starts few test processes.
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sr/app/command_line.h"
#include "support/test_support.h"

namespace {

const char* const kScene = "define tri V1 -1 -1 0; V2 1 -1 0; V3 0 1 0; P white V1 V2 V3; defend;\n";
const char* const kUser = "eye 0 0 5\nlook 0 0 0\nsize 16 12\nambient 0.5\n";

const char* const kPrograms[] = {"softgra", "raca", "check",     "donut",     "cylinder",         "sphere",
                                 "lathe",   "import", "lint",   "scene2pov", "scene2obj", "compare-renderers"};

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

/// A scratch folder with a scene and a user file.
struct Files {
    srtest::TempDir dir;
    std::string scene = dir.write("scene.obj", kScene), user = dir.write("user.txt", kUser);
    std::string both() const { return scene + " " + user; }
};

/// A command line that must be refused as a usage error: `program` on the scratch files
/// (writing x.png) with `args` added, and the message it must give.
struct UsageCase {
    const char* program;
    std::string args, message;
};

/// Runs each case and checks it is refused before any work: status 2, stderr's first line
/// `PROGRAM: error: MESSAGE (see PROGRAM --help)`, nothing on standard output.
void expect_usage_errors(const Files& f, const std::vector<UsageCase>& cases) {
    const std::string out = " -o " + f.dir.file("x.png");
    for (const UsageCase& c : cases) {
        SCOPED_TRACE(c.args);
        const srtest::RunResult r = srtest::run_program(c.program, f.both() + out + " " + c.args);
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(first_line(r.err), std::string(c.program) + ": error: " + c.message + " (see " + c.program + " --help)");
        EXPECT_TRUE(r.out.empty());
    }
}

TEST(EveryProgram, VersionHelpAndUnknownOptions) {
    for (const char* p : kPrograms) {
        SCOPED_TRACE(p);
        const srtest::RunResult version = srtest::run_program(p, "--version");
        EXPECT_EQ(version.status, 0);  // scene2pov used to exit 106
        EXPECT_EQ(version.out, std::string(p) + " " SR_VERSION "\n");
        const srtest::RunResult help = srtest::run_program(p, "--help");
        EXPECT_EQ(help.status, 0);
        EXPECT_NE(help.out.find("Example"), std::string::npos) << help.out;
        // The word, not the letters ("perspective" is fine).
        EXPECT_FALSE(std::regex_search(help.out, std::regex(R"(\bspec\b|formats\.md)", std::regex::icase)))
            << "help cites a document that does not ship";
        // One line, whatever is wrong first (here a missing argument, or the unknown option).
        const srtest::RunResult bogus = srtest::run_program(p, "--bogus");
        EXPECT_EQ(bogus.status, 2);  // scene2pov used to exit 109
        EXPECT_EQ(bogus.err.rfind(std::string(p) + ": error: ", 0), 0u) << bogus.err;
        EXPECT_EQ(bogus.err.find('\n'), bogus.err.size() - 1) << bogus.err;
    }
}

TEST(EveryProgram, MisspelledOptionsAreNamed) {
    Files f;
    for (const char* p : {"softgra", "raca", "scene2pov", "compare-renderers"}) {
        const std::string out = std::string(p) == "compare-renderers" ? "" : " -o " + f.dir.file("x.png");
        const srtest::RunResult bogus = srtest::run_program(p, f.both() + out + " --bogus");
        EXPECT_EQ(bogus.status, 2);
        EXPECT_EQ(bogus.err, std::string(p) + ": error: unknown option '--bogus' (see " + p + " --help)\n");
    }
    const srtest::RunResult a = srtest::run_program("softgra", f.both() + " -o " + f.dir.file("x.png") + " --shadding phong");
    EXPECT_EQ(a.status, 2);
    EXPECT_EQ(a.err, "softgra: error: unknown option '--shadding' (did you mean '--shading'?) (see softgra --help)\n");
    const srtest::RunResult b = srtest::run_program("raca", f.both() + " -o " + f.dir.file("x.png") + " --no-shadow");
    EXPECT_EQ(first_line(b.err), "raca: error: unknown option '--no-shadow' (did you mean '--no-shadows'?) (see raca --help)");
    const srtest::RunResult c = srtest::run_program("softgra", f.both() + " -o " + f.dir.file("x.png") + " extra");
    EXPECT_EQ(first_line(c.err), "softgra: error: unexpected argument 'extra' (see softgra --help)");
    // Without the files as well: the misspelling is named first, not what it left missing.
    for (const char* p : {"softgra", "sphere"}) {
        const srtest::RunResult alone = srtest::run_program(p, std::string(p) == "softgra" ? "--shadding phong" : "--nmae ball");
        EXPECT_EQ(alone.status, 2) << p;
        EXPECT_EQ(first_line(alone.err), std::string(p) == "softgra"
                                             ? "softgra: error: unknown option '--shadding' (did you mean '--shading'?) (see softgra --help)"
                                             : "sphere: error: unknown option '--nmae' (did you mean '--name'?) (see sphere --help)");
    }
    // A negative number is a value, not an option.
    const srtest::RunResult negative = srtest::run_program("softgra", f.both() + " --size -5 10");
    EXPECT_EQ(first_line(negative.err), "softgra: error: --size: expected a whole number in [1, 1048576], found '-5' (see softgra --help)");
}

// An option of the other renderer says whose it is (the lists checked against each
// program's options: each is the other's and not this one's); a short option written with
// '=' is refused with the two right spellings (-o=x.png named a file '=x.png'); a count of
// values CLI11 refused is said in these words, not its own.
TEST(EveryProgram, WrongPlaceWrongFormWrongCount) {
    Files f;
    const std::string out = " -o " + f.dir.file("x.png");
    // The source's lists (sr::cli::renderer_only_options), against both programs' --help.
    const std::string softgra_help = srtest::run_program("softgra", "--help").out,
                      raca_help = srtest::run_program("raca", "--help").out;
    for (const auto& [program, options] : sr::cli::renderer_only_options()) {
        ASSERT_TRUE(program == "softgra" || program == "raca") << program;
        const std::string& has = program == "softgra" ? softgra_help : raca_help;
        const std::string& lacks = program == "softgra" ? raca_help : softgra_help;
        for (const std::string& option : options) {
            EXPECT_NE(has.find(option + " "), std::string::npos) << option;
            EXPECT_EQ(lacks.find(option + " "), std::string::npos) << option;
        }
    }
    expect_usage_errors(
        f, {{"raca", "--shading phong", "unknown option '--shading' (an option of softgra, not raca)"},
            {"softgra", "--no-shadows", "unknown option '--no-shadows' (an option of raca, not softgra)"},
            {"softgra", "-o=y.png", "'-o=y.png' would give -o the value '=y.png': write -o y.png or --output=y.png"},
            {"softgra", "--size 40", "--size needs 2 values, found 1"},
            {"raca", "--crop 1 2 3", "--crop needs 4 values, found 3"},
            {"softgra", "-o y.png", "--output is given more than once (it takes 1 value)"},
            {"softgra", "--size 4 3 --size 8 6", "--size is given more than once (it takes 2 values)"},
            {"softgra", "--size", "--size needs 2 values, found none"},
            {"softgra", "-o=", "-o needs a value: write -o VALUE"},
            // A slip or a cut of the other renderer's option: said as that one.
            {"raca", "--wire", "unknown option '--wire' ('--wireframe' is an option of softgra, not raca)"},
            {"softgra", "--no-shadow", "unknown option '--no-shadow' ('--no-shadows' is an option of raca, not softgra)"},
            {"softgra", "--gamma 1e-400",
             "--gamma: '1e-400' is too close to 0 for a double (it would round to 0) (expected a number in (0, 100])"}});
    // --help comes before any other mistake.
    EXPECT_EQ(srtest::run_program("softgra", "-o=x.png --help").status, 0);
}

TEST(EveryProgram, CompareRenderersTakesTheRenderersOwnOptions) {
    // The renderers' names and defaults, run, not only listed in --help.
    Files f;
    const srtest::RunResult r = srtest::run_program(
        "compare-renderers", f.both() + " --size 32 24 --normals interpolated --no-shadows --softgra-aa 3x3 --raca-aa grid --quiet");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("psnr_db:"), std::string::npos) << r.out;
    EXPECT_EQ(r.err, "") << "--quiet";
}

// raca --aa refine subdivides deeper than the paper's one level unless told (--help says
// 3), and takes --aa-depth and --aa-map without a warning; compare-renderers does the same.
TEST(EveryProgram, RefineHasItsOwnDefaultDepth) {
    Files f;
    auto render = [&](const std::string& args) {
        const std::string out = f.dir.file("r.ppm");
        const srtest::RunResult r = srtest::run_program("raca", f.both() + " --quiet -o " + out + " " + args);
        EXPECT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.err, "") << args;
        return srtest::read_text(out);
    };
    const std::string plain = render("--aa refine"), three = render("--aa refine --aa-depth 3");
    EXPECT_EQ(plain, three);
    EXPECT_NE(plain, render("--aa refine --aa-depth 1"));
    render("--aa refine --aa-depth 2 --aa-map " + f.dir.file("m.png"));
    EXPECT_TRUE(srtest::file_exists(f.dir.file("m.png")));
    auto primary = [&](const std::string& args) {
        const srtest::RunResult r = srtest::run_program("compare-renderers", f.both() + " --quiet --raca-aa refine " + args);
        EXPECT_EQ(r.status, 0) << r.err;
        const std::size_t at = r.out.find("raca.rays.primary: ");
        EXPECT_NE(at, std::string::npos) << r.out;
        return r.out.substr(at, r.out.find('\n', at) - at);
    };
    // Its keys are the renderers' own (raca --stats prints raca.rays.primary too).
    EXPECT_EQ(primary(""), primary("--aa-depth 3"));
    EXPECT_NE(primary(""), primary("--aa-depth 1"));
}

// --crease DEG overrides the user file's crease, in both renderers and in compare-renderers.
TEST(EveryProgram, CreaseOverridesTheUserFile) {
    srtest::TempDir dir;
    const std::string scene = dir.write("cube.obj",
                                        "define cube V1 0 0 0; V2 1 0 0; V3 1 1 0; V4 0 1 0; V5 0 0 1; V6 1 0 1; V7 1 1 1;"
                                        " V8 0 1 1; P red V5 V6 V7 V8; P red V2 V1 V4 V3; P green V6 V2 V3 V7;"
                                        " P green V1 V5 V8 V4; P blue V8 V7 V3 V4; P blue V1 V2 V6 V5; defend;\n"
                                        "define scene call cube translate -0.5 -0.5 -0.5 rotate y 35 rotate x 25; defend;\n");
    const std::string view = "eye 0 0.6 3.2\nlook 0 0 0\nsize 40 30\nlight 3 4 5 0.8\nks 0.4\n";
    const std::string plain = dir.write("plain.txt", view), sharp = dir.write("sharp.txt", view + "crease 30\n");
    auto image = [&](const std::string& program, const std::string& user, const std::string& args) {
        const std::string out = dir.file("out.ppm");
        const srtest::RunResult r = srtest::run_program(program, scene + " " + user + " -o " + out + " --quiet " + args);
        EXPECT_EQ(r.status, 0) << r.err;
        return srtest::read_text(out);
    };
    for (const std::string program : {"softgra", "raca"}) {
        SCOPED_TRACE(program);
        const std::string smooth = program == "raca" ? "--normals interpolated" : "--shading phong";
        const std::string rounded = image(program, plain, smooth), edged = image(program, sharp, smooth);
        EXPECT_NE(rounded, edged);
        EXPECT_EQ(image(program, plain, smooth + " --crease 30"), edged);
        EXPECT_EQ(image(program, sharp, smooth + " --crease 180"), rounded);
    }
    const srtest::RunResult r = srtest::run_program(
        "compare-renderers", scene + " " + plain + " --quiet --runs 1 --normals interpolated --crease 30 --softgra-out " +
                                 dir.file("s.ppm") + " --raca-out " + dir.file("r.ppm"));
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(srtest::read_text(dir.file("s.ppm")), image("softgra", sharp, ""));
    EXPECT_EQ(srtest::read_text(dir.file("r.ppm")), image("raca", sharp, "--normals interpolated"));
}

// Enumerations take their names only, and say which they are.
TEST(EveryProgram, EnumeratedOptions) {
    Files f;
    expect_usage_errors(
        f, {{"softgra", "--shading phon", "--shading: expected flat, gouraud or phong, found 'phon' (did you mean 'phong'?)"},
            {"softgra", "--shading 2", "--shading: expected flat, gouraud or phong, found '2'"},
            {"raca", "--aa 1", "--aa: expected none, corners, adaptive, grid or refine, found '1'"},
            {"raca", "--normals smooth", "--normals: expected plane or interpolated, found 'smooth'"},
            {"raca", "--accel 0", "--accel: expected spheres or bvh, found '0'"},
            {"compare-renderers", "--raca-aa grids", "--raca-aa: expected none, corners, adaptive, grid or refine, found "
                                                     "'grids' (did you mean 'grid'?)"}});
    // Any case of a name is that name.
    EXPECT_EQ(srtest::run_program("softgra", f.both() + " -o " + f.dir.file("x.png") + " --shading PHONG").status, 0);
    // And of a grid (3X3 used to be refused, NONE too).
    for (const char* aa : {"3X3", "NONE"}) {
        const srtest::RunResult r =
            srtest::run_program("softgra", f.both() + " -o " + f.dir.file("x.png") + " --aa " + aa + " --stats");
        EXPECT_EQ(r.status, 0) << aa << ": " << r.err;
    }
}

// Numbers are decimal, finite and in range; the range is said in a few words.
// A whole number is read as decimal whatever its leading zeros (CLI11 read --size 010 010
// as octal: an 8x8 image), and may carry a '+' as the decimal options may.
TEST(EveryProgram, WholeNumbersAreDecimal) {
    Files f;
    for (const char* program : {"softgra", "raca"}) {
        const srtest::RunResult r = srtest::run_program(
            program, f.both() + " -o " + f.dir.file("x.png") + " --size 010 +08 --threads 01 --stats --quiet");
        EXPECT_EQ(r.status, 0) << program << ": " << r.err;
        EXPECT_NE(r.out.find("\nwidth: 10\nheight: 8\n"), std::string::npos) << program << ": " << r.out;
        EXPECT_NE(r.out.find("\nthreads: 1\n"), std::string::npos) << program << ": " << r.out;
    }
}

TEST(EveryProgram, NumbersAreCheckedBeforeAnyWork) {
    Files f;
    expect_usage_errors(
        f, {{"softgra", "--gamma nan", "--gamma: expected a decimal number, found 'nan'"},
            {"softgra", "--gamma inf", "--gamma: expected a decimal number, found 'inf'"},
            {"softgra", "--gamma 0x10", "--gamma: expected a decimal number, found '0x10'"},
            {"softgra", "--gamma 0", "--gamma: expected a number in (0, 100], found 0"},
            {"raca", "--aa-threshold nan", "--aa-threshold: expected a decimal number, found 'nan'"},
            {"raca", "--aa-threshold 2", "--aa-threshold: expected a number in [0, 1], found 2"},
            {"raca", "--aa-depth 9", "--aa-depth: expected a whole number in [1, 8], found 9"},
            {"softgra", "--threads -1", "--threads: expected a whole number in [0, 1024], found '-1'"},
            {"softgra", "--threads 0x2", "--threads: expected a whole number in [0, 1024], found '0x2'"},
            {"softgra", "--threads 1e3", "--threads: expected a whole number in [0, 1024], found '1e3'"},
            {"softgra", "--size -5 10", "--size: expected a whole number in [1, 1048576], found '-5'"},
            {"softgra", "--max-polygons -1",
             "--max-polygons: expected a whole number >= 0, found '-1'"},
            // Beyond what the type holds: said so, not taken for a typing slip.
            {"softgra", "--max-polygons 99999999999999999999999",
             "--max-polygons: '99999999999999999999999' is too large (expected a whole number >= 0, at most "
             "9223372036854775807)"},
            {"softgra", "--gamma 1e400", "--gamma: '1e400' is beyond what a double holds (expected a number in (0, 100])"},
            {"compare-renderers", "--size 0 0", "--size: expected a whole number in [1, 65536], found 0"},
            {"compare-renderers", "--size -5 10",
             "--size: expected a whole number in [1, 65536], found '-5'"},
            {"compare-renderers", "--threads -1",
             "--threads: expected a whole number in [0, 1024], found '-1'"},
            {"softgra", "--crease 200", "--crease: expected a number in (0, 180], found 200"},
            {"softgra", "--crease -1", "--crease: expected a number in (0, 180], found -1"},
            {"raca", "--crease 0", "--crease: expected a number in (0, 180], found 0"},
            {"raca", "--crease nan", "--crease: expected a decimal number, found 'nan'"},
            {"compare-renderers", "--crease 180.5", "--crease: expected a number in (0, 180], found 180.5"}});
    EXPECT_FALSE(srtest::file_exists(f.dir.file("x.png")));
}

// Every output an option names is checked before the render, as -o is: exit 1 with the
// reason, nothing written (raca used to render and write its image first).
TEST(EveryProgram, OutputPathsAreCheckedBeforeRendering) {
    Files f;
    const std::string image = f.dir.file("x.png"), gone = f.dir.file("gone");
    struct Case {
        const char* program;
        std::string args;
    };
    for (const Case& c : {Case{"raca", "-o " + image + " --aa-map " + gone + "/m.png"},
                          Case{"softgra", "-o " + image + " --stats-json " + gone + "/s.json"},
                          Case{"raca", "-o " + image + " --stats-json " + gone + "/s.json"},
                          Case{"compare-renderers", "--heatmap " + gone + "/d.png"},
                          Case{"compare-renderers", "--raca-out " + gone + "/r.png"}}) {
        SCOPED_TRACE(c.args);
        const srtest::RunResult r = srtest::run_program(c.program, f.both() + " " + c.args);
        EXPECT_EQ(r.status, 1);
        EXPECT_EQ(r.err, std::string(c.program) + ": error: output folder '" + gone + "' does not exist\n");
        EXPECT_TRUE(r.out.empty());
        EXPECT_FALSE(srtest::file_exists(image));
    }
    const srtest::RunResult dir_out = srtest::run_program("softgra", f.both() + " -o " + f.dir.path());
    EXPECT_EQ(dir_out.status, 1);
}

// An option that does nothing in the chosen mode says so.
TEST(EveryProgram, OptionsThatDoNothingWarn) {
    Files f;
    const std::string out = " -o " + f.dir.file("x.png") + " --quiet";
    struct Case {
        const char* program;
        std::string args, warning;
    };
    for (const Case& c : {Case{"raca", "--aa none --aa-map " + f.dir.file("m.png"),
                               "--aa-map does nothing with --aa none (only adaptive and refine subdivide)"},
                          Case{"raca", "--aa corners --aa-depth 2",
                               "--aa-depth does nothing with --aa corners (only adaptive and refine subdivide)"},
                          Case{"raca", "--aa-samples 4", "--aa-samples does nothing with --aa adaptive (only grid takes it)"},
                          Case{"softgra", "--wireframe --shading phong",
                               "--shading does nothing with --wireframe (edges take their polygon's colour)"},
                          Case{"softgra", "--shading flat --crease 30",
                               "--crease does nothing with flat shading or --wireframe (no vertex normals are used)"},
                          Case{"raca", "--crease 30",
                               "--crease does nothing with --normals plane (only interpolated normals use vertex normals)"}}) {
        SCOPED_TRACE(c.args);
        const srtest::RunResult r = srtest::run_program(c.program, f.both() + out + " " + c.args);
        EXPECT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.err, std::string(c.program) + ": warning: " + c.warning + "\n");
    }
    const srtest::RunResult pgm = srtest::run_program("softgra", f.both() + " -o " + f.dir.file("x.pgm") + " --quiet");
    EXPECT_EQ(pgm.err, "softgra: warning: .pgm holds grey: writing the luminance, as --mono does\n");
    EXPECT_TRUE(srtest::run_program("softgra", f.both() + " -o " + f.dir.file("y.pgm") + " --quiet --mono").err.empty());
    const srtest::RunResult exr = srtest::run_program("softgra", f.both() + " -o " + f.dir.file("x.exr") + " --gamma 2.2");
    EXPECT_EQ(exr.err, "softgra: warning: --gamma does nothing for .exr (floats are stored linear)\n");
}

// Swapped positionals: the message says which file looks like which.
TEST(EveryProgram, SwappedFilesAreNamed) {
    Files f;
    const srtest::RunResult r = srtest::run_program("softgra", f.user + " " + f.scene + " -o " + f.dir.file("x.png"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(first_line(r.err).find(" (this looks like an object file: the object file comes first, then the user file)"),
              std::string::npos)
        << r.err;
    // A user file given as the object file (with a good user file after it).
    const srtest::RunResult s = srtest::run_program("raca", f.user + " " + f.user + " -o " + f.dir.file("x.png"));
    EXPECT_EQ(s.status, 2);
    EXPECT_NE(first_line(s.err).find(" (this looks like a user file: the object file comes first, then the user file)"),
              std::string::npos)
        << s.err;
}

TEST(Generators, MessagesUsageAndOutputFile) {
    srtest::TempDir dir;
    const srtest::RunResult red = srtest::run_program("sphere", "red 1");
    EXPECT_EQ(red.status, 2);
    EXPECT_EQ(red.err, "sphere: error: r: 'red' is not a number\n");
    EXPECT_TRUE(red.out.empty());
    const srtest::RunResult help = srtest::run_program("check", "--help");
    EXPECT_NE(help.out.find("Usage: check NX NZ [SIZE [COLOR1 COLOR2]] [OPTIONS]"), std::string::npos) << help.out;
    // -o FILE as well as stdout, the same bytes.
    const srtest::RunResult to_stdout = srtest::run_program("sphere", "1 4 6");
    const srtest::RunResult to_file = srtest::run_program("sphere", "1 4 6 -o " + dir.file("ball.obj"));
    EXPECT_EQ(to_file.status, 0) << to_file.err;
    EXPECT_TRUE(to_file.out.empty());
    EXPECT_EQ(srtest::read_text(dir.file("ball.obj")), to_stdout.out);
    const srtest::RunResult nowhere = srtest::run_program("donut", "1 0.3 -o " + dir.file("gone/d.obj"));
    EXPECT_EQ(nowhere.status, 1);
    EXPECT_EQ(nowhere.err, "donut: error: output folder '" + dir.file("gone") + "' does not exist\n");
}

// The extent of a scene, for placing and framing it without a script.
TEST(EveryProgram, TheExtentOfAScene) {
    Files f;
    const srtest::RunResult stats = srtest::run_program("softgra", f.both() + " -o " + f.dir.file("x.png") + " --stats");
    EXPECT_NE(stats.out.find("scene.bounds.min: -1 -1 0\n"), std::string::npos) << stats.out;
    EXPECT_NE(stats.out.find("scene.bounds.max: 1 1 0\n"), std::string::npos) << stats.out;
    EXPECT_NE(stats.out.find("scene.sphere.center: "), std::string::npos);
    const std::string mesh = f.dir.write("m.obj", "v -1 0 0\nv 3 0 0\nv 0 2 0\nf 1 2 3\n");
    const srtest::RunResult import = srtest::run_program("import", mesh);
    EXPECT_NE(import.out.find("// bounds: min -1 0 0  max 3 2 0  centre 1 1 0  radius 2.23606798\n"), std::string::npos)
        << import.out;
    const srtest::RunResult lint = srtest::run_program("lint", f.scene + " --bounds");
    EXPECT_EQ(lint.out, "bounds: min -1 -1 0  max 1 1 0  centre 0 0 0  radius 1.41421356\n");
}

// Misspelled or borrowed words in the input files get a hint.
TEST(EveryProgram, HintsForInputFiles) {
    Files f;
    struct Case {
        std::string scene, user, message;
    };
    const std::string good_user = kUser;
    for (const Case& c : {Case{kScene, "eye 0 0 5\nlook 0 0 0\nlights 1 1 1 1\n", "unknown key 'lights' (did you mean 'light'?)"},
                          Case{kScene, "eye 0 0 5\nlook 0 0 0\nspecular 0.3\n", "unknown key 'specular' (did you mean 'ks'?)"},
                          Case{kScene, "eye 0 0 5\nlook 0 0 0\nresolution 8 6\n", "unknown key 'resolution' (did you mean 'size'?)"},
                          Case{kScene, "eye 0 0 5\nlook 0 0 0\ngloss 3\nglos 4\n", "unknown key 'glos' (did you mean 'gloss'?)"},
                          Case{kScene, "# a comment\neye 0 0 5\nlook 0 0 0\n", "unknown key '#' (comments start with '//'; '#' starts none)"},
                          Case{"defin tri;\n", good_user, "expected 'define' or 'include', found 'defin' (did you mean 'define'?)"},
                          Case{"# a comment\n", good_user, "comments start with '//'; '#' starts none"},
                          Case{std::string(kScene) + "define scene call tri rotat z 5; defend;\n", good_user,
                               "unknown transform 'rotat' (did you mean 'rotate'?)"},
                          Case{"define a v1 0 0 0; defend;\n", good_user,
                               "unknown statement 'v1' (vertex names start with an upper-case 'V')"}}) {
        SCOPED_TRACE(c.message);
        const std::string scene = f.dir.write("s.obj", c.scene), user = f.dir.write("u.txt", c.user);
        const srtest::RunResult r = srtest::run_program("softgra", scene + " " + user + " -o " + f.dir.file("x.png"));
        EXPECT_EQ(r.status, 2);
        const std::string line = first_line(r.err);
        EXPECT_EQ(line.substr(line.find(": error: ") + 9), c.message) << line;
    }
}

TEST(EveryProgram, TileScriptChecksItsArguments) {
    srtest::TempDir dir;
    const std::string script = std::string(SR_SOURCE_DIR) + "/scripts/render-tiles.sh";
    const srtest::RunResult no_renderer =
        srtest::run_command(script + " nosuchrenderer s.obj u.txt " + dir.file("o.png") + " 8 8 4");
    EXPECT_EQ(no_renderer.status, 2);
    EXPECT_EQ(no_renderer.err,
              "render-tiles: error: renderer 'nosuchrenderer' not found (give softgra or raca, a path or a name on PATH)\n");
    const srtest::RunResult no_folder =
        srtest::run_command(script + " " + srtest::program_path("softgra") + " s.obj u.txt " + dir.file("gone/o.png") + " 8 8 4");
    EXPECT_EQ(no_folder.status, 1);
    EXPECT_EQ(no_folder.err, "render-tiles: error: output folder '" + dir.file("gone") + "' does not exist\n");
}

}  // namespace

#include "support/test_support.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sr/file/library.h"
#include "sr/geometry/flatten.h"
#include "sr/file/parser.h"

namespace srtest {
namespace fs = std::filesystem;

TempDir::TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "srtest-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
}

TempDir::~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
}

std::string TempDir::write(const std::string& name, const std::string& text) const {
    std::string p = file(name);
    fs::create_directories(fs::path(p).parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

std::string shell_quote(const std::string& s) {
    std::string out(1, '\'');
    for (char c : s) {
        if (c == '\'')
            out += "'\\''";
        else
            out += c;
    }
    out += '\'';
    return out;
}

std::string program_path(const std::string& program) { return std::string(SR_BIN_DIR) + "/" + program; }

RunResult run_program(const std::string& program, const std::string& args, const std::string& stdin_text) {
    return run_command(program_path(program) + " " + args, stdin_text);
}

RunResult run_command(const std::string& command, const std::string& stdin_text) {
    TempDir io;
    std::string in = io.write("stdin", stdin_text);
    std::string cmd = "(" + command + ") <" + in + " >" + io.file("stdout") + " 2>" + io.file("stderr");
    int raw = std::system(cmd.c_str());
    RunResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    r.out = read_text(io.file("stdout"));
    r.err = read_text(io.file("stderr"));
    return r;
}

sr::Scene scene_from_text(const std::string& object_text) {
    sr::ObjectLibrary lib;
    sr::parse_object_text(object_text, "test.obj", lib);
    return sr::flatten(lib);
}

sr::PlacedScene placed_from_text(const std::string& object_text) {
    sr::ObjectLibrary lib;
    sr::parse_object_text(object_text, "test.obj", lib);
    return sr::PlacedScene(lib, sr::PlacedScene::PolygonLimit::Placed);
}

sr::UserSettings user_from_text(const std::string& user_text) { return sr::parse_user_text(user_text, "user.txt"); }

sr::Image read_image(const std::string& path, int* channels) { return sr::read_image(path, channels); }

bool file_exists(const std::string& path) { return fs::exists(path); }

std::string read_text(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::ostringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

}  // namespace srtest

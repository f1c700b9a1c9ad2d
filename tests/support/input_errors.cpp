#include "support/input_errors.h"

#include "sr/file/library.h"
#include "sr/file/parser.h"
#include "sr/file/read_objects.h"
#include "sr/file/user_file.h"
#include "sr/geometry/flatten.h"
#include "sr/util/error.h"

namespace srtest {

std::string object_error(const std::string& text, sr::Limits limits) {
    try {
        sr::ObjectLibrary lib(limits);
        sr::parse_object_text(text, "test.obj", lib);
        sr::flatten(lib);
    } catch (const sr::InputError& e) {
        return e.headline();
    }
    return "no error";
}

std::string object_file_error(const std::string& path, sr::Limits limits) {
    try {
        sr::ObjectLibrary lib = sr::load_object_file(path, limits);
        sr::flatten(lib);
    } catch (const sr::InputError& e) {
        return e.headline();
    }
    return "no error";
}

std::string object_input_error(const std::string& path, int threads) {
    try {
        sr::read_objects(path, sr::Limits{}, threads);
    } catch (const sr::InputError& e) {
        return e.headline();
    }
    return "no error";
}

std::string user_error(const std::string& text) {
    try {
        sr::parse_user_text(text, "user.txt");
    } catch (const sr::InputError& e) {
        return e.headline();
    }
    return "no error";
}

}  // namespace srtest

// import: converts a mesh (Wavefront OBJ, binary STL and PLY; others through Assimp) into the paper's
// object format on stdout, shared vertices kept, so it can be called, placed and instanced.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>
#include <utility>


#include "mesh_writer.h"
#include "sr/app/command_line.h"
#include "sr/util/atomic_file.h"
#include "sr/file/mesh_import.h"
#include "sr/file/parser.h"

namespace {

/// Collects the importer's builder calls into a generator Mesh for the one object writer.
class MeshCollector : public sr::ObjectBuilder {
public:
    sr::tools::Mesh out;
    void define(const std::string& name, const sr::FileLoc&) override { out.name = name; }
    void vertex(std::string_view name, const glm::dvec3& p, const sr::FileLoc&) override {
        index_[std::string(name)] = out.add_vertex(std::string(name), p);
    }
    void polygon(const glm::vec3& c, std::span<const sr::VertexRef> refs, const sr::FileLoc&) override {
        char word[8];
        auto byte = [](float v) { return static_cast<unsigned>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
        std::snprintf(word, sizeof word, "#%02X%02X%02X", byte(c.x), byte(c.y), byte(c.z));
        sr::tools::Mesh::Face f{colour(word), {}};
        for (const sr::VertexRef& r : refs) f.vertices.push_back(index_.at(std::string(r.name)));
        out.faces.push_back(std::move(f));
    }
    void call(const std::string&, const sr::FileLoc&, const std::vector<sr::Transform>&, const sr::FileLoc&) override {}
    void defend(const sr::FileLoc&) override {}

private:
    std::uint32_t colour(const std::string& word) {
        auto [it, fresh] = colours_.emplace(word, 0);
        if (fresh) it->second = out.add_color(word);
        return it->second;
    }
    std::map<std::string, std::uint32_t> index_;
    std::map<std::string, std::uint32_t> colours_;
};

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"import: a mesh (Wavefront OBJ, binary STL or PLY; others read by Assimp) as an object file of the paper's\n"
                 "format, on stdout or in -o FILE; its header comment gives the mesh's bounding box.",
                 "import"};
    sr::cli::set_conventions(app);
    std::string path, name, output;
    app.add_option("MESH", path, "Mesh file; - reads standard input")->required();
    app.add_option("--name", name, "The object's define name (default: the file's stem)");
    app.add_option("-o,--output", output, "Write the object file to FILE (whole or not at all) instead of stdout")
        ->type_name("FILE");
    app.footer("Example:\n  import bunny.ply --name bunny -o bunny.obj");
    if (auto status = sr::cli::parse(app, argc, argv)) return *status;
    std::string why;
    if (!output.empty() && !sr::AtomicFile::can_write(output, why)) {
        std::cerr << "import: error: " << why << "\n";
        return 1;
    }
    if (name.empty()) {
        name = std::filesystem::path(path).stem().string();
        for (char& c : name)
            if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-')) c = '_';
        if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0])) || name[0] == '.' || name[0] == '-')
            name = "mesh_" + name;
    }
    if (!sr::is_object_name(name)) {
        std::cerr << "import: error: --name: '" << name << "' is not an object name ([A-Za-z_][A-Za-z0-9_.-]*)\n";
        return 2;
    }
    try {
        const sr::InputFile in = sr::read_input(path, sr::Limits{}.max_file_bytes, [](std::string_view, bool) {
            return sr::Reading{sr::Content::Binary};
        });
        std::string word;
        if (sr::looks_like_object_file(in.bytes, &word) && !word.empty())
            throw sr::InputError(sr::FileLoc{in.name, 1, 1}, "already an object file of the paper's format (it starts with '" +
                                                                 word + "'): it needs no import");
        MeshCollector collector;
        sr::MeshData mesh = sr::read_mesh(in, sr::Limits{}.max_file_bytes);
        const std::string bounds = sr::cli::describe_bounds(sr::box_of(mesh.positions));
        collector.mesh(name, std::move(mesh), sr::FileLoc{in.name, 1, 1});
        collector.out.comments.push_back("imported from " + std::filesystem::path(path).filename().string() +
                                          " by import " SR_VERSION);
        collector.out.comments.push_back("bounds: " + bounds);
        std::ostringstream text;  // all or nothing
        sr::tools::write_object(text, collector.out);
        if (!output.empty()) {
            sr::write_file_atomically(output, text.str());
            return 0;
        }
        std::cout << text.str();
        std::cout.flush();
        if (!std::cout) throw sr::RuntimeFailure("cannot write the object file to stdout");
        return 0;
    } catch (const sr::InputError& e) {
        std::cerr << e.report() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "import: error: " << e.what() << "\n";
        return 1;
    }
}

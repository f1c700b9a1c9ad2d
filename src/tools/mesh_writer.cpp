#include "mesh_writer.h"

#include <charconv>
#include <system_error>

namespace sr::tools {

std::uint32_t Mesh::add_vertex(std::string vertex_name, const glm::dvec3& p) {
    vertices.push_back({std::move(vertex_name), p});
    return static_cast<std::uint32_t>(vertices.size() - 1);
}

std::uint32_t Mesh::add_color(std::string word) {
    colors.push_back(std::move(word));
    return static_cast<std::uint32_t>(colors.size() - 1);
}

std::string format_number(double x) {
    if (x == 0) return "0";  // also turns -0 into 0
    char buf[64];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);  // shortest round-trip form
    if (ec != std::errc()) return "0";                          // cannot happen for 64 bytes
    return std::string(buf, end);
}

void write_object(std::ostream& out, const Mesh& mesh) {
    for (const std::string& c : mesh.comments) out << "// " << c << "\n";
    out << "define " << mesh.name << "\n";
    for (const Mesh::Vertex& v : mesh.vertices)
        out << "  " << v.name << " " << format_number(v.position.x) << " " << format_number(v.position.y) << " "
            << format_number(v.position.z) << ";\n";
    for (const Mesh::Face& f : mesh.faces) {
        out << "  P " << mesh.colors[f.color];
        for (std::uint32_t i : f.vertices) out << " " << mesh.vertices[i].name;
        out << ";\n";
    }
    out << "defend;\n";
}

}  // namespace sr::tools

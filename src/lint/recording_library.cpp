// The builder that keeps each polygon's vertex list as written, and reading an object file
// through it.
#include <algorithm>

#include "checks.h"
#include "sr/file/read_objects.h"

namespace sr::lint {

void RecordingLibrary::saw(const FileLoc& loc) {
    if (files_.empty() || files_.back() != loc.file)
        if (std::find(files_.begin(), files_.end(), loc.file) == files_.end()) files_.push_back(loc.file);
}

void RecordingLibrary::define(const std::string& name, const FileLoc& loc) {
    library_.define(name, loc);
    saw(loc);
    raw_.emplace_back();
    names_.clear();
}

void RecordingLibrary::vertex(std::string_view name, const glm::dvec3& p, const FileLoc& loc) {
    library_.vertex(name, p, loc);  // throws on a duplicate name
    names_[std::string(name)] = static_cast<std::uint32_t>(library_.definitions().back().positions.size() - 1);
}

void RecordingLibrary::polygon(const glm::vec3& color, std::span<const VertexRef> refs, const FileLoc& loc) {
    library_.polygon(color, refs, loc);  // throws on an undefined vertex
    saw(loc);
    std::vector<std::uint32_t> as_written;
    as_written.reserve(refs.size());
    for (const VertexRef& r : refs) as_written.push_back(names_.at(std::string(r.name)));
    raw_.back().push_back(std::move(as_written));
}

void RecordingLibrary::call(const std::string& name, const FileLoc& name_loc, const std::vector<Transform>& ts,
                            const FileLoc& loc) {
    library_.call(name, name_loc, ts, loc);
    saw(loc);
}

void RecordingLibrary::defend(const FileLoc& loc) {
    library_.defend(loc);
    names_.clear();
}

void read_objects(const std::string& path, RecordingLibrary& rec) {
    // As the renderers do: the paper's format, or a mesh by its content.
    sr::read_objects(path, rec, Limits{}.max_file_bytes);
}

}  // namespace sr::lint

#pragma once
/// The lint checks: what renders badly, found in an object file (read through a builder
/// that keeps the polygon statements as written) and in a user file. Each check is one
/// small function; lint_objects() runs those of the object file, check_gloss() the user
/// file's. docs/lint.md says what each warning means and how to fix it. Defined by family:
/// recording_library.cpp, polygon_checks.cpp, edge_checks.cpp (T-junctions, winding),
/// placement_checks.cpp (calls), user_file_checks.cpp, lint_objects.cpp (all of it).
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "sr/file/library.h"
#include "sr/util/numerics.h"

namespace sr::lint {

/// One finding. Warnings count (and fail --werror); notes only inform.
struct Diagnostic {
    enum class Kind { Warning, Note };
    Kind kind = Kind::Warning;
    FileLoc loc;       ///< the P statement, the call statement or the user-file key
    std::string what;  ///< the message, without location
};

/// `FILE:LINE:COL: warning: WHAT` (or `note:`).
std::string format(const Diagnostic& d);

/// The thresholds of the checks (the values docs/lint.md gives).
struct Thresholds {
    double planarity = numerics::kLintPlanarity;  ///< max distance from the Newell plane / polygon size
    double zero_area = numerics::kZeroArea;       ///< |Newell vector| ≤ this × perimeter² (flatten's rule)
    double sliver = numerics::kLintSliver;        ///< area / longest edge² below this
    double reflex = numerics::kLintReflex;        ///< a corner turns the wrong way by more than this (sine)
    double on_edge = numerics::kLintOnEdge;       ///< T-junction: distance to the edge / edge length
    double float_detail = 16777216.0;     ///< 2^24: coordinate magnitude / shortest edge
    double gloss_max = 1e4;               ///< glossiness above this is a warning
    std::uint64_t t_junction_work = 50'000'000;  ///< T-junction tests (vertex against edge, grid cell) per object
};

/// A builder that forwards every statement to an ObjectLibrary and also keeps each
/// polygon's vertex list as written (repeats included), which the library drops.
class RecordingLibrary : public ObjectBuilder {
public:
    // The builder statements: each goes to the library first (which throws InputError on
    // bad input, as for the renderers), then is recorded.
    void define(const std::string& name, const FileLoc& loc) override;
    void vertex(std::string_view name, const glm::dvec3& p, const FileLoc& loc) override;
    void polygon(const glm::vec3& color, std::span<const VertexRef> vertices, const FileLoc& loc) override;
    void call(const std::string& name, const FileLoc& name_loc, const std::vector<Transform>& transforms,
              const FileLoc& loc) override;
    void defend(const FileLoc& loc) override;

    /// The definitions, exactly as the renderers would load them.
    const ObjectLibrary& library() const { return library_; }
    /// raw()[d][p]: the vertex indices of polygon p of definition d, as listed.
    const std::vector<std::vector<std::vector<std::uint32_t>>>& raw() const { return raw_; }
    /// The files statements came from, in the order first seen (for sorting output).
    const std::vector<std::string>& files() const { return files_; }

private:
    void saw(const FileLoc& loc);
    ObjectLibrary library_;
    std::vector<std::vector<std::vector<std::uint32_t>>> raw_;
    std::unordered_map<std::string, std::uint32_t> names_;  // vertex names of the open definition
    std::vector<std::string> files_;
};

/// Reads the object file at `path` (and what it includes) into `rec`; like the renderers, a
/// file that is not in the paper's format is read as a mesh when Assimp can read it.
void read_objects(const std::string& path, RecordingLibrary& rec);

/// What the polygon checks need of one polygon, measured once.
struct PolygonShape {
    std::vector<glm::dvec3> points;  ///< its corners (consecutive repeats already dropped)
    glm::dvec3 newell{0.0};          ///< Newell vector: twice the area along the normal
    double area = 0;                 ///< |newell| / 2
    double perimeter = 0;
    double longest_edge = 0;
    double shortest_edge = 0;        ///< the shortest edge of non-zero length (0 if none)
    double size = 0;                 ///< diagonal of its bounding box
    bool zero_area = true;           ///< draws nothing (flatten's degenerate rule)
};

/// Measures polygon `p` of `d`.
PolygonShape measure(const Definition& d, std::size_t p, const Thresholds& t = {});

/// A name for messages: `polygon N of 'OBJECT'` (N from 1 within the object).
std::string polygon_name(const Definition& d, std::size_t p);

// ---- per polygon: each appends at most one warning, at the P statement ----

/// A vertex listed more than once (consecutive or not; the library drops consecutive repeats).
void check_repeated_vertices(const Definition& d, std::size_t p, const std::vector<std::uint32_t>& raw,
                             std::vector<Diagnostic>& out);
/// Zero area (fewer than 3 distinct corners, or collinear): the renderers draw nothing.
void check_zero_area(const Definition& d, std::size_t p, const PolygonShape& s, std::vector<Diagnostic>& out);
/// A sliver: area / longest edge² < 1e-3 (but not zero): thinner than the samples that find it.
void check_sliver(const Definition& d, std::size_t p, const PolygonShape& s, const Thresholds& t,
                  std::vector<Diagnostic>& out);
/// Not planar: a corner farther from the Newell plane than 1e-6 × the polygon's size.
void check_non_planar(const Definition& d, std::size_t p, const PolygonShape& s, const Thresholds& t,
                      std::vector<Diagnostic>& out);
/// Concave (a corner turns against the normal) or self-crossing (the outline winds twice).
void check_concave(const Definition& d, std::size_t p, const PolygonShape& s, const Thresholds& t,
                   std::vector<Diagnostic>& out);
/// Coordinates so large against the shortest edge (> 2^24) that single precision loses the shape.
void check_large_coordinates(const Definition& d, std::size_t p, const PolygonShape& s, const Thresholds& t,
                             std::vector<Diagnostic>& out);

// ---- per object ----

/// T-junctions: a vertex of one polygon strictly inside an edge of another polygon of the same
/// object (a crack may open along that edge). Vertices are hashed into a grid, so the cost is
/// about linear; an object that needs more than Thresholds::t_junction_work tests (vertices
/// against edges, grid cells visited) is left part-checked, with a note at its `define`.
void check_t_junctions(const Definition& d, const std::vector<char>& draws, const Thresholds& t,
                       std::vector<Diagnostic>& out);
/// Inconsistent winding: an edge (by vertex name) that two polygons run in the same direction.
void check_winding(const Definition& d, const std::vector<char>& draws, std::vector<Diagnostic>& out);

// ---- per call ----

/// A call whose transform has a negative determinant (a reflection).
void check_mirrored_call(const ObjectLibrary& lib, const Definition& d, std::size_t c, std::vector<Diagnostic>& out);

/// What single precision needs to know of an object with everything it calls, in its own
/// coordinates: its box, and bounds over its polygons of |coordinate| / that polygon's edge.
struct Extent {
    glm::dvec3 lo{0.0}, hi{0.0};  ///< bounding box (both 0 when empty)
    bool empty = true;
    double worst_ratio = 0;   ///< ≥ max over polygons of largest |coordinate| / its shortest edge
    double inverse_edge = 0;  ///< ≥ 1 / the shortest edge of any polygon (0: none)
};
/// The extents of all definitions, in order (callees come first), with a warning at each call
/// whose placement pushes worst_ratio above 2^24 when the called object alone is below it.
/// A placement x -> A x + t bounds a polygon's ratio by (‖A‖∞ r + |t|∞ / e) / σmin(A), so
/// the bound is kept per object from its calls without flattening.
std::vector<Extent> check_large_placements(const ObjectLibrary& lib, const Thresholds& t,
                                           std::vector<Diagnostic>& out);

/// The smallest singular value of `m`: the most a placement shrinks any length.
double min_singular_value(const glm::dmat3& m);

// ---- user file ----

/// `gloss 0` (the specular term is a flat ks over half of every lit surface) or above 10^4
/// (a highlight too small to sample). `text` is a user file already accepted by the parser.
void check_gloss(std::string_view text, const std::string& file_name, const Thresholds& t,
                 std::vector<Diagnostic>& out);

// ---- all of it ----

/// Every object-file check over every definition, sorted by file (in reading order), line, column.
std::vector<Diagnostic> lint_objects(const RecordingLibrary& rec, const Thresholds& t = {});

/// Sorts diagnostics by file (in the order of `files`; unknown files last), line and column; stable.
void sort_diagnostics(std::vector<Diagnostic>& ds, const std::vector<std::string>& files);

}  // namespace sr::lint

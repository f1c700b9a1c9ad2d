// A Wavefront OBJ read as its lines arrive (read_input's LineSink): several MiB, so that
// it comes in many reads with lines cut between them; the mesh, the errors' lines and
// columns, and what is held as text, against the same file read whole.
#include <sys/stat.h>

#include <algorithm>
#include <random>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "sr/file/input.h"
#include "sr/file/mesh_import.h"
#include "sr/file/read_objects.h"
#include "support/input_errors.h"
#include "support/test_support.h"

namespace {

/// An OBJ of `rows` × `rows` vertices in a wavy grid, a quad or two triangles a cell, three materials, comments and normals between, lines of many lengths (so
/// that the reads cut lines at every kind of place): about 3 MiB for 300 rows.
std::string grid_obj(int rows) {
    std::string s = "# a grid\nmtllib grid.mtl\n";
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < rows; ++i) {
            s += "v " + std::to_string(i) + "." + std::to_string(j * 7 % 1000) + " " + std::to_string((i * j) % 13) +
                 ".0625 " + std::to_string(j) + (i % 5 == 0 ? "   # a comment of some length\n" : "\n");
            if (i % 9 == 0) s += "vn 0 1 0\n";
        }
    const char* materials[] = {"red", "green", "none at all"};
    for (int j = 0; j + 1 < rows; ++j) {
        s += "usemtl " + std::string(materials[j % 3]) + "\n";
        for (int i = 0; i + 1 < rows; ++i) {
            const int a = j * rows + i + 1, b = a + 1, c = a + rows, d = c + 1;
            if (i % 3 == 0) s += "f " + std::to_string(a) + "/1/1 " + std::to_string(b) + "//1 " + std::to_string(d) + " " + std::to_string(c) + "\n";
            else s += "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(d) + "\nf -" +
                      std::to_string(rows * rows - a + 1) + " " + std::to_string(d) + " " + std::to_string(c) + "\n";
        }
    }
    return s;
}

void expect_same_mesh(const sr::Definition& a, const sr::MeshData& b) {
    ASSERT_EQ(a.positions.size(), b.positions.size());
    EXPECT_TRUE(std::equal(a.positions.begin(), a.positions.end(), b.positions.begin()));
    ASSERT_EQ(a.corners.size(), b.corners.size());
    EXPECT_TRUE(std::equal(a.corners.begin(), a.corners.end(), b.corners.begin()));
    ASSERT_EQ(a.colors.size(), b.colors.size());
    EXPECT_TRUE(std::equal(a.colors.begin(), a.colors.end(), b.colors.begin()));
}

/// A sink that keeps what it is given, and checks that it comes in whole lines, in order.
class Recording : public sr::LineSink {
public:
    void take(std::string_view lines, int first_line) override {
        EXPECT_EQ(first_line, next_line_);
        EXPECT_FALSE(lines.empty());
        EXPECT_FALSE(ended_) << "a take after one that did not end its line";
        ended_ = lines.back() != '\n';  // only the last may end without a line end
        next_line_ += static_cast<int>(std::count(lines.begin(), lines.end(), '\n'));
        text += lines;
        ++takes;
    }
    void plan(std::uint64_t size, const std::function<std::string(std::uint64_t, std::size_t)>& sample) override {
        planned = size;
        sampled = sample(size - 10, 100);  // past the end: what there is
    }
    std::string text, sampled;
    std::uint64_t planned = 0;
    int takes = 0;

private:
    int next_line_ = 1;
    bool ended_ = false;
};

}  // namespace

TEST(ObjStream, AnObjReadAsItsLinesArriveIsTheMeshReadWhole) {
    srtest::TempDir dir;
    dir.write("grid.mtl", "newmtl red\nKd 1 0 0\nnewmtl green\nKd 0 0.5 0\n");
    const std::string text = grid_obj(300);
    ASSERT_GT(text.size(), 3u << 20);
    const std::string path = dir.write("grid.obj", text);
    const sr::MeshData whole = sr::read_obj(sr::read_text_input(path, sr::Limits{}.max_file_bytes), sr::Limits{}.max_file_bytes);
    EXPECT_EQ(whole.positions.size(), 300u * 300u);
    EXPECT_EQ(whole.polygon_count(), 299u * (100u + 2u * 199u));
    // From the file: many 1 MiB reads.
    const sr::ObjectLibrary lib = sr::read_objects(path, sr::Limits{});
    ASSERT_EQ(lib.definitions().size(), 1u);
    expect_same_mesh(lib.definitions()[0], whole);
    EXPECT_EQ(lib.definitions()[0].colors[0], glm::vec3(1, 0, 0));
    EXPECT_EQ(lib.definitions()[0].colors.back(), glm::vec3(0, 0.5f, 0));  // the last row's: 298 % 3 == 1
    // From a FIFO written in odd-sized pieces: reads of any size, lines cut anywhere.
    const std::string fifo = dir.file("grid-fifo.obj");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::thread writer([&] {
        FILE* f = std::fopen(fifo.c_str(), "w");
        if (!f) return;
        for (std::size_t at = 0, piece = 1; at < text.size(); at += piece, piece = piece * 7 % 40009 + 1)
            std::fwrite(text.data() + at, 1, std::min(piece, text.size() - at), f), std::fflush(f);
        std::fclose(f);
    });
    const sr::ObjectLibrary piped = sr::read_objects(fifo, sr::Limits{});
    writer.join();
    ASSERT_EQ(piped.definitions().size(), 1u);
    expect_same_mesh(piped.definitions()[0], whole);
}

TEST(ObjStream, TheSinkGetsWholeLinesAndOnlyTheHeadIsHeld) {
    srtest::TempDir dir;
    const std::string text = grid_obj(300) + "f 1 2 3";  // the last line without its end
    const std::string path = dir.write("grid.obj", text);
    Recording sink;
    const sr::InputFile in = sr::read_input(path, sr::Limits{}.max_file_bytes, [&](std::string_view, bool) {
        return sr::Reading{sr::Content::Text, UINT64_MAX, &sink};
    });
    EXPECT_EQ(sink.text, text);
    EXPECT_GT(sink.takes, 3);
    EXPECT_EQ(sink.planned, text.size());
    EXPECT_EQ(sink.sampled, text.substr(text.size() - 10));
    EXPECT_LE(in.bytes.size(), 1u << 20);  // the head decided from, not the file
    EXPECT_EQ(in.bytes, std::string_view(text).substr(0, in.bytes.size()));
}

TEST(ObjStream, ErrorsPastTheFirstReadsAreAtTheirLineAndColumn) {
    srtest::TempDir dir;
    const std::string text = grid_obj(300);
    const int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
    const std::string path = dir.file("bad.obj");
    auto error_of = [&](const std::string& tail) { return srtest::object_input_error(dir.write("bad.obj", text + tail)); };
    EXPECT_EQ(error_of("v 1 2\n"),
              path + ":" + std::to_string(lines + 1) + ":6: error: expected a coordinate, found the end of the line");
    EXPECT_EQ(error_of("f 1 2 3\nf 1 2 99999999\n"), path + ":" + std::to_string(lines + 2) +
                                                          ":7: error: vertex index 99999999 names no vertex (90000 defined so far)");
    EXPECT_EQ(error_of("# fine\nv 0 0\x01 0\n"),
              path + ":" + std::to_string(lines + 2) + ":6: error: unexpected control character (byte 0x01)");
}

TEST(ObjStream, OnSeveralThreadsTheMeshAndTheErrorsAreThoseOfOne) {
    // Each read of 1 MiB is cut into parts read at once, the later ones apart from the mesh
    // (their materials and negative indices settled as they are appended, in order).
    srtest::TempDir dir;
    dir.write("grid.mtl", "newmtl red\nKd 1 0 0\nnewmtl green\nKd 0 0.5 0\n");
    const std::string text = grid_obj(300);
    const std::string path = dir.write("grid.obj", text);
    const sr::ObjectLibrary one = sr::read_objects(path, sr::Limits{}, 1);
    ASSERT_EQ(one.definitions().size(), 1u);
    for (int threads : {2, 3, 4}) {
        const sr::ObjectLibrary many = sr::read_objects(path, sr::Limits{}, threads);
        ASSERT_EQ(many.definitions().size(), 1u);
        const sr::Definition& a = one.definitions()[0];
        const sr::Definition& b = many.definitions()[0];
        EXPECT_TRUE(std::equal(a.positions.begin(), a.positions.end(), b.positions.begin(), b.positions.end())) << threads;
        EXPECT_TRUE(std::equal(a.corners.begin(), a.corners.end(), b.corners.begin(), b.corners.end())) << threads;
        EXPECT_TRUE(std::equal(a.starts.begin(), a.starts.end(), b.starts.begin(), b.starts.end())) << threads;
        EXPECT_TRUE(std::equal(a.colors.begin(), a.colors.end(), b.colors.begin(), b.colors.end())) << threads;
    }
    // Errors three quarters into a read (in a later part), among the vertices and among the
    // faces: each where one thread finds it, with its line and column.
    auto with_line_at = [&](std::size_t offset, const std::string& line) {
        const std::size_t at = text.find('\n', offset) + 1;
        return dir.write("bad.obj", text.substr(0, at) + line + text.substr(at));
    };
    const std::size_t mib = std::size_t(1) << 20, last_full = text.size() / mib - 1;
    ASSERT_GE(last_full, 2u);
    // In the first part of a read, in a middle one (of four), in the last; among the
    // vertices and among the faces.
    for (std::size_t offset : {mib + mib / 8, mib + 3 * mib / 8, mib + 3 * mib / 4, last_full * mib + 3 * mib / 8,
                               last_full * mib + 3 * mib / 4}) {
        const int line = static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(text.find('\n', offset) + 1), '\n')) + 1;
        for (const std::string bad : {"v 1 2 y\n", "f 1 2 99999999\n", "f 1 2 -99999999\n", "f 0 1 2\n", "mtllib grid.mtl\nf 1 2 x\n"}) {
            const std::string p = with_line_at(offset, bad);
            const std::string expected = srtest::object_input_error(p, 1);
            EXPECT_EQ(expected.rfind(p + ":" + std::to_string(line + (bad[0] == 'm' ? 1 : 0)) + ":", 0), 0u) << expected;
            for (int threads : {2, 3, 4}) EXPECT_EQ(srtest::object_input_error(p, threads), expected) << bad << threads;
        }
    }
    // Faces that count back to vertices of their own part, and a material switch with no
    // face after it in its part: the same mesh on any thread count.
    const std::string good = with_line_at(mib + 3 * mib / 4, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nusemtl green\n");
    const sr::ObjectLibrary good_one = sr::read_objects(good, sr::Limits{}, 1);
    for (int threads : {2, 3, 4}) {
        const sr::ObjectLibrary many = sr::read_objects(good, sr::Limits{}, threads);
        const sr::Definition& a = good_one.definitions()[0];
        const sr::Definition& b = many.definitions()[0];
        EXPECT_TRUE(std::equal(a.corners.begin(), a.corners.end(), b.corners.begin(), b.corners.end())) << threads;
        EXPECT_TRUE(std::equal(a.colors.begin(), a.colors.end(), b.colors.begin(), b.colors.end())) << threads;
    }
}

TEST(ObjStream, RandomTextsReadTheSameOnOneThreadAndOnSeveral) {
    // Texts of 1.5 MiB of random statements — vertices, faces by positive and negative
    // indices in every '/' form, points and lines, material switches, comments, blank and
    // CRLF lines — some with one error somewhere: the mesh, or the message, of one thread.
    srtest::TempDir dir;
    dir.write("m.mtl", "newmtl a\nKd 1 0 0\nnewmtl b\nKd 0 0 1\n");
    std::mt19937 rng(7);
    auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
    for (int round = 0; round < 8; ++round) {
        std::string text = "mtllib m.mtl\n";
        int vertices = 0;
        const bool with_error = round % 2 == 1;
        const std::size_t error_at = (std::size_t(1) << 20) / 4 * (1 + static_cast<std::size_t>(pick(5)));
        bool erred = false;
        while (text.size() < 3 * (std::size_t(1) << 19)) {
            if (with_error && !erred && text.size() > error_at) {
                const char* bad[] = {"v 1 x 2\n", "f 1 2 0\n", "f 1 2 -999999\n", "f 1 2 999999\n", "f 1 q 2\n"};
                text += bad[pick(5)];
                erred = true;
                continue;
            }
            const int kind = vertices < 3 ? 0 : pick(10);
            if (kind <= 4) {
                text += "v " + std::to_string(pick(1000)) + "." + std::to_string(pick(100)) + " " + std::to_string(pick(50)) +
                        " -" + std::to_string(pick(70)) + (pick(7) == 0 ? "\r\n" : "\n");
                ++vertices;
            } else if (kind <= 7) {
                text += "f";
                const int corners = 1 + pick(5);
                for (int c = 0; c < corners; ++c) {
                    const int v = 1 + pick(vertices);
                    const std::string index = std::to_string(pick(3) == 0 ? -(vertices - v + 1) : v);
                    const char* forms[] = {"", "/1", "//2", "/3/4"};
                    text += " " + index + forms[pick(4)];
                }
                text += pick(9) == 0 ? " # a comment\n" : "\n";
            } else if (kind == 8) {
                const char* names[] = {"a", "b", "none"};
                text += std::string("usemtl ") + names[pick(3)] + "\n";
            } else {
                text += pick(2) == 0 ? "\n" : "# a comment line\n";
            }
        }
        const std::string path = dir.write("r.obj", text);
        const std::string one_error = srtest::object_input_error(path, 1);
        EXPECT_EQ(one_error == "no error", !with_error) << one_error;
        for (int threads : {2, 3, 4}) {
            EXPECT_EQ(srtest::object_input_error(path, threads), one_error) << "round " << round << ", " << threads;
            if (with_error) continue;
            const sr::ObjectLibrary one = sr::read_objects(path, sr::Limits{}, 1);
            const sr::ObjectLibrary many = sr::read_objects(path, sr::Limits{}, threads);
            const sr::Definition& a = one.definitions()[0];
            const sr::Definition& b = many.definitions()[0];
            EXPECT_TRUE(std::equal(a.positions.begin(), a.positions.end(), b.positions.begin(), b.positions.end()));
            EXPECT_TRUE(std::equal(a.corners.begin(), a.corners.end(), b.corners.begin(), b.corners.end()));
            EXPECT_TRUE(std::equal(a.starts.begin(), a.starts.end(), b.starts.begin(), b.starts.end()));
            EXPECT_TRUE(std::equal(a.colors.begin(), a.colors.end(), b.colors.begin(), b.colors.end()));
        }
    }
}

// Malformed object files (docs/scene-format.md): each must be refused with the exact headline
// `FILE:LINE:COL: error: WHAT`, the position being that of the offending token. Each case
// is checked twice: through the library (parse + flatten of a string named test.obj),
// and end to end through softgra (exit status 2, that headline as stderr's first line,
// no output file).
#include <gtest/gtest.h>

#include "scene_test_util.h"

namespace {

using scenetest::expect_softgra_input_error;
using scenetest::kGoodUser;
using scenetest::object_error;

// `expected` with "{obj}" replaced by `file`.
std::string with_file(std::string expected, const std::string& file) {
    for (std::size_t at; (at = expected.find("{obj}")) != std::string::npos;) expected.replace(at, 5, file);
    return expected;
}

// Six lines defining `tri`; cases that need a callable object start with it, so their
// own lines are numbered from 7.
#define TRI "define tri\n  V1 -1 -1 0;\n  V2 1 -1 0;\n  V3 0 1 0;\n  P white V1 V2 V3;\ndefend;\n"
// Three vertices on line 2 of object `a`; the polygon under test goes on line 3.
#define A3 "define a\n  V1 0 0 0; V2 1 0 0; V3 0 1 0;\n"

#define OBJECT_ERROR(Name, text, where_what)                                               \
    TEST(ParserErrors, Name) {                                                               \
        EXPECT_EQ(object_error(text), with_file(std::string("test.obj:") + (where_what), "test.obj")); \
    }                                                                                        \
    TEST(ProgramObjectErrors, Name) {                                                        \
        expect_softgra_input_error(text, kGoodUser, std::string("{obj}:") + (where_what));   \
    }

// The same for a file whose first word is neither `define` nor `include`: the programs
// then also try it as a mesh, and may add why it is not one after the parser's message.
#define OBJECT_ERROR_FIRST_WORD(Name, text, where_what)                                        \
    TEST(ParserErrors, Name) {                                                               \
        EXPECT_EQ(object_error(text), with_file(std::string("test.obj:") + (where_what), "test.obj")); \
    }                                                                                        \
    TEST(ProgramObjectErrors, Name) {                                                        \
        expect_softgra_input_error(text, kGoodUser, std::string("{obj}:") + (where_what), "", true); \
    }

// --- keywords and statements ---
OBJECT_ERROR(UnknownStatement, "define a\n  V1 0 0 0;\n  Q red V1;\ndefend;\n", "3:3: error: unknown statement 'Q'")
OBJECT_ERROR_FIRST_WORD(UnknownTopLevelKeyword, "object a\n", "1:1: error: expected 'define' or 'include', found 'object'")
OBJECT_ERROR_FIRST_WORD(KeywordsAreLowerCase, "\nDEFINE a\n", "2:1: error: expected 'define' or 'include', found 'DEFINE' (did you mean 'define'?)")
OBJECT_ERROR(PolygonKeywordIsUpperCase, A3 "  p red V1 V2 V3;\ndefend;\n", "3:3: error: unknown statement 'p' (the polygon statement is an upper-case 'P')")
OBJECT_ERROR(LoneVIsNotAVertexName, "define a\n  V 0 0 0;\ndefend;\n", "2:3: error: unknown statement 'V'")
OBJECT_ERROR(StraySemicolonInDefine, "define a\n  V1 0 0 0;\n  ;\n", "3:3: error: expected a statement, found ';'")
OBJECT_ERROR(BadObjectName, "define 9lives\n", "1:8: error: expected an object name after 'define', found '9lives'")
OBJECT_ERROR(QuotedObjectName, "define \"a\"\n",
             "1:8: error: expected an object name after 'define', found string \"a\"")
OBJECT_ERROR(DefineWithoutName, "define\n", "2:1: error: expected an object name after 'define', found end of file")
OBJECT_ERROR(ControlCharacter, "define a\n  V1 0 0 0;\x02\n", "2:12: error: unexpected control character (byte 0x02)")

// --- missing ';' ---
OBJECT_ERROR(MissingSemicolonAfterVertex, "define a\n  V1 0 0 0\n  V2 1 0 0;\n",
             "3:3: error: expected ';' after the vertex's 3 coordinates, found 'V2'")
OBJECT_ERROR(MissingSemicolonAfterPolygon, A3 "  P red V1 V2 V3\ndefend;\n",
             "4:1: error: expected a vertex name (V...) or ';', found 'defend'")
OBJECT_ERROR(MissingSemicolonAfterCall, TRI "define s\n  call tri translate 1 2 3\ndefend;\n",
             "9:1: error: unknown transform 'defend' (translate, rotate, scale or mirror)")
OBJECT_ERROR(MissingSemicolonAfterDefend, A3 "  P red V1 V2 V3;\ndefend\ndefine b\n",
             "5:1: error: expected ';' after defend, found 'define'")
OBJECT_ERROR(MissingSemicolonAtEndOfFile, A3 "  P red V1 V2 V3;\ndefend",
             "4:7: error: expected ';' after defend, found end of file")
OBJECT_ERROR(IncludeMissingSemicolon, "include \"x.obj\"\n" TRI,
             "2:1: error: expected ';' after include, found 'define'")

// --- vertices ---
OBJECT_ERROR(UndefinedVertex, "define a\n  V1 0 0 0; V2 1 0 0;\n  P red V1 V2 V9;\ndefend;\n",
             "3:15: error: undefined vertex 'V9' in object 'a'")
OBJECT_ERROR(VertexUsedBeforeItsDefinition, "define a\n  V1 0 0 0; V2 1 0 0;\n  P red V1 V2 V3;\n  V3 0 1 0;\ndefend;\n",
             "3:15: error: undefined vertex 'V3' in object 'a'")
OBJECT_ERROR(VertexNamesAreLocalToTheirObject,
             A3 "  P red V1 V2 V3;\ndefend;\ndefine b\n  V1 0 0 0; V2 1 0 0;\n  P red V1 V2 V3;\ndefend;\n",
             "7:15: error: undefined vertex 'V3' in object 'b'")
OBJECT_ERROR(DuplicateVertex, "define a\n  V1 0 0 0;\n  V2 1 0 0;\n  V1 0 1 0;\ndefend;\n",
             "4:3: error: vertex 'V1' defined twice in object 'a'")
OBJECT_ERROR(VertexMissingCoordinate, "define a\n  V1 0 0;\n", "2:9: error: vertex 'V1' needs 3 coordinates, found 2")
OBJECT_ERROR(VertexExtraCoordinate, "define a\n  V1 0 0 0 0;\n",
             "2:12: error: expected ';' after the vertex's 3 coordinates, found '0'")
OBJECT_ERROR(VertexCoordinateNotANumber, "define a\n  V1 0 zero 0;\n", "2:8: error: bad number 'zero'")

// --- numbers ---
OBJECT_ERROR(BadNumberNan, "define a\n  V1 0 nan 0;\n", "2:8: error: bad number 'nan'")
OBJECT_ERROR(BadNumberInf, "define a\n  V1 inf 0 0;\n", "2:6: error: bad number 'inf'")
OBJECT_ERROR(BadNumberNegativeInf, "define a\n  V1 0 0 -inf;\n", "2:10: error: bad number '-inf'")
OBJECT_ERROR(BadNumberOverflow, "define a\n  V1 0 0 1e999;\n", "2:10: error: number '1e999' is beyond what a double holds")
OBJECT_ERROR(BadNumberUnderflow, "define a\n  V1 0 0 1e-999;\n",
             "2:10: error: number '1e-999' is too close to 0 for a double (it would round to 0)")
OBJECT_ERROR(BadNumberTrailingGarbage, "define a\n  V1 1.5x 0 0;\n", "2:6: error: bad number '1.5x'")
OBJECT_ERROR(BadNumberHex, "define a\n  V1 0x1 0 0;\n", "2:6: error: bad number '0x1'")
OBJECT_ERROR(BadNumberInTranslate, TRI "define s\n  call tri translate 1 NaN 0;\ndefend;\n",
             "8:24: error: bad number 'NaN'")
OBJECT_ERROR(BadRotateAngle, TRI "define s\n  call tri rotate x inf;\ndefend;\n", "8:21: error: bad number 'inf'")

// --- polygons and colours ---
OBJECT_ERROR(PolygonWithTwoVertices, "define a\n  V1 0 0 0; V2 1 0 0;\n  P red V1 V2;\ndefend;\n",
             "3:3: error: polygon needs at least 3 vertices, found 2")
OBJECT_ERROR(PolygonWithNoVertices, A3 "  P red;\ndefend;\n", "3:3: error: polygon needs at least 3 vertices, found 0")
OBJECT_ERROR(PolygonWithoutColour, A3 "  P V1 V2 V3;\ndefend;\n",
             "3:5: error: expected a colour (a name or #RRGGBB), found 'V1'")
OBJECT_ERROR(VertexReferenceNotAName, A3 "  P red V1 V2 3;\ndefend;\n",
             "3:15: error: expected a vertex name (V...) or ';', found '3'")
OBJECT_ERROR(QuotedVertexReference, A3 "  P red V1 V2 \"V3\";\ndefend;\n",
             "3:15: error: expected a vertex name or ';', found string \"V3\"")
OBJECT_ERROR(BadColourName, A3 "  P reddish V1 V2 V3;\ndefend;\n",
             "3:5: error: expected a colour (a name or #RRGGBB), found 'reddish'")
OBJECT_ERROR(ColourNamesAreLowerCase, A3 "  P Red V1 V2 V3;\ndefend;\n",
             "3:5: error: expected a colour (a name or #RRGGBB), found 'Red' (did you mean 'red'?)")
OBJECT_ERROR(MisspeltColourName, A3 "  P purpel V1 V2 V3;\ndefend;\n",
             "3:5: error: expected a colour (a name or #RRGGBB), found 'purpel' (did you mean 'purple'?)")
OBJECT_ERROR(BadHexColourDigit, A3 "  P #12345G V1 V2 V3;\ndefend;\n",
             "3:5: error: expected a colour (a name or #RRGGBB), found '#12345G'")
OBJECT_ERROR(ShortHexColour, A3 "  P #FFF V1 V2 V3;\ndefend;\n",
             "3:5: error: expected a colour (a name or #RRGGBB), found '#FFF'")

// --- objects and calls ---
OBJECT_ERROR(UndefinedObject, TRI "define s\n  call cube;\ndefend;\n",
             "8:8: error: undefined object 'cube' (objects may only call objects defined before them)")
OBJECT_ERROR(CallBeforeDefinition, "define s\n  call tri;\ndefend;\n" TRI,
             "2:8: error: undefined object 'tri' (objects may only call objects defined before them)")
OBJECT_ERROR(ObjectCallsItself, A3 "  P red V1 V2 V3;\n  call a scale 2;\ndefend;\n", "4:8: error: object 'a' calls itself")
OBJECT_ERROR(DuplicateObject, TRI TRI, "7:1: error: object 'tri' defined twice (first at {obj}:1:1)")
OBJECT_ERROR(CallWithoutName, TRI "define s\n  call ;\ndefend;\n",
             "8:8: error: expected an object name after 'call', found ';'")
OBJECT_ERROR(ZeroScale, TRI "define s\n  call tri scale 0;\ndefend;\n", "8:18: error: scale factor must be non-zero")
OBJECT_ERROR(ZeroScaleComponent, TRI "define s\n  call tri scale 1 0 2;\ndefend;\n",
             "8:20: error: scale factor must be non-zero")
OBJECT_ERROR(NegativeZeroScaleComponent, TRI "define s\n  call tri scale 2 2 -0;\ndefend;\n",
             "8:22: error: scale factor must be non-zero")
OBJECT_ERROR(BadRotateAxis, TRI "define s\n  call tri rotate w 90;\ndefend;\n",
             "8:19: error: expected axis x, y or z after 'rotate', found 'w'")
OBJECT_ERROR(BadMirrorAxis, TRI "define s\n  call tri mirror X;\ndefend;\n",
             "8:19: error: expected axis x, y or z after 'mirror', found 'X'")
OBJECT_ERROR(UnknownTransform, TRI "define s\n  call tri shear 1;\ndefend;\n",
             "8:12: error: unknown transform 'shear' (translate, rotate, scale or mirror)")
OBJECT_ERROR(TranslateMissingValue, TRI "define s\n  call tri translate 1 2;\ndefend;\n",
             "8:25: error: expected a number, found ';'")
OBJECT_ERROR(RotateMissingAngle, TRI "define s\n  call tri rotate z;\ndefend;\n",
             "8:20: error: expected a number, found ';'")

// --- blocks and top level ---
OBJECT_ERROR(UnterminatedDefine, "// c\n\n  define a\n  V1 0 0 0;\n",
             "5:1: error: unterminated define 'a' (opened at line 3, column 3)")
OBJECT_ERROR(DefineInsideDefine, "define a\n  V1 0 0 0;\ndefine b\n",
             "3:1: error: 'define' inside define 'a' (missing 'defend;'?)")
OBJECT_ERROR(IncludeInsideDefine, "define a\n  include \"x.obj\";\n", "2:3: error: 'include' is allowed at top level only")
OBJECT_ERROR(IncludeWithoutQuotes, "include x.obj;\n", "1:9: error: expected a quoted file name after 'include', found 'x.obj'")
OBJECT_ERROR(UnterminatedString, "include \"x.obj;\n", "1:9: error: unterminated string")
OBJECT_ERROR_FIRST_WORD(VertexAtTopLevel, "V1 0 0 0;\n", "1:1: error: 'V1' outside a define block")
OBJECT_ERROR(PolygonAtTopLevel, TRI "P red V1 V2 V3;\n", "7:1: error: 'P' outside a define block")
OBJECT_ERROR(CallAtTopLevel, TRI "  call tri;\n", "7:3: error: 'call' outside a define block")
OBJECT_ERROR_FIRST_WORD(DefendAtTopLevel, "defend;\n", "1:1: error: 'defend' outside a define block")
OBJECT_ERROR(StraySemicolonAtTopLevel, TRI ";\n", "7:1: error: expected 'define' or 'include', found ';'")
OBJECT_ERROR(EmptyFile, "", "1:1: error: no object defined: nothing to render")
OBJECT_ERROR(OnlyComments, "// nothing\n\n   // here\n", "1:1: error: no object defined: nothing to render")
OBJECT_ERROR(RootWithoutPolygons, "define empty\n  V1 0 0 0;\ndefend;\n",
             "1:1: error: object 'empty' has no polygons: nothing to render")
OBJECT_ERROR(RootWithoutPolygonsAtItsDefine,
             "define tri V1 0 0 0; V2 1 0 0; V3 0 1 0; P red V1 V2 V3; defend;\n// the root\n  define group V1 0 0 0; defend;\n",
             "3:3: error: object 'group' has no polygons: nothing to render")

// --- CRLF files report the same positions ---
OBJECT_ERROR(CrlfFilePositions, "define a\r\n  V1 0 0 0;\r\n  V2 1 0 0;\r\n  P red V1 V2 V7;\r\ndefend;\r\n",
             "4:15: error: undefined vertex 'V7' in object 'a'")
// Columns on the first line count from the byte after the byte-order mark.
OBJECT_ERROR(ByteOrderMarkFilePositions, "\xEF\xBB\xBF" "define a V1 0 0 0 ;;\n",
             "1:20: error: expected a statement, found ';'")

#undef OBJECT_ERROR
#undef OBJECT_ERROR_FIRST_WORD

TEST(ParserErrors, ErrorReportShowsTheSourceLineAndCaret) {
    try {
        sr::ObjectLibrary lib;
        sr::parse_object_text("define a\n\tV1 0 0 0; V2 1 0 0;\n\tP red V1 V2 V9;\r\ndefend;\n", "t.obj", lib);
        FAIL() << "no error";
    } catch (const sr::InputError& e) {
        EXPECT_EQ(e.headline(), "t.obj:3:14: error: undefined vertex 'V9' in object 'a'");
        EXPECT_EQ(e.report(), "t.obj:3:14: error: undefined vertex 'V9' in object 'a'\n"
                              "  \tP red V1 V2 V9;\n"
                              "  \t            ^");
    }
}

TEST(ProgramObjectErrors, ReportHasCaretLine) {
    srtest::TempDir dir;
    std::string obj = dir.write("s.obj", TRI "define s\n  call tri scale 1 0 2;\ndefend;\n");
    std::string user = dir.write("u.txt", kGoodUser);
    srtest::RunResult r = srtest::run_program("softgra", obj + " " + user + " -o " + dir.file("o.png"));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, obj + ":8:20: error: scale factor must be non-zero\n"
                           "    call tri scale 1 0 2;\n"
                           "                     ^\n");
}

TEST(ProgramObjectErrors, NotAnObjectFileNorAMeshKeepsThePosition) {
    // Comments and blank lines before the first word: the position is still that word's.
    scenetest::expect_softgra_input_error("// c\n\n  box a;\n", kGoodUser,
                                          "{obj}:3:3: error: expected 'define' or 'include', found 'box'", "", true);
}

TEST(ProgramObjectErrors, MissingObjectFile) {
    srtest::TempDir dir;
    std::string user = dir.write("u.txt", kGoodUser);
    srtest::RunResult r = srtest::run_program("softgra", dir.file("nope.obj") + " " + user + " -o " + dir.file("o.png"));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(scenetest::first_line(r.err), dir.file("nope.obj") + ":1:1: error: cannot open file: No such file or directory");
    EXPECT_FALSE(srtest::file_exists(dir.file("o.png")));
}

TEST(ProgramObjectErrors, ObjectFileIsAFolder) {
    srtest::TempDir dir;
    std::string user = dir.write("u.txt", kGoodUser);
    srtest::RunResult r = srtest::run_program("softgra", dir.path() + " " + user + " -o " + dir.file("o.png"));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(scenetest::first_line(r.err), dir.path() + ":1:1: error: is a directory, not a file");
}

}  // namespace

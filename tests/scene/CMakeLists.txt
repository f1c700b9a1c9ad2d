# Tests of the scene library (lexer, parser, transforms, flattening, user file, image
# writer) and of the shared command line, some run end to end through softgra.
sr_test(scene_lexer_test lexer_test.cpp)
sr_test(scene_parser_errors_test parser_errors_test.cpp)
sr_test(scene_parser_test parser_test.cpp)
sr_test(scene_vertex_index_test vertex_index_test.cpp)
sr_test(scene_transforms_test transforms_test.cpp)
sr_test(scene_flatten_test flatten_test.cpp)
# The crease angle: softgra's and raca's smooth normals, image against image.
sr_test(scene_crease_test crease_test.cpp)
sr_test(scene_limits_test limits_test.cpp)
sr_test(scene_user_file_test user_file_test.cpp)
sr_test(scene_image_test image_test.cpp program_output_test.cpp)
sr_test(scene_cli_test cli_test.cpp)
# Reads the files' metadata and sample types through OpenImageIO itself.
target_link_libraries(scene_image_test PRIVATE PkgConfig::OIIO)

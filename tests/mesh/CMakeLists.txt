sr_test(mesh_import_test mesh_import_test.cpp)
target_link_libraries(mesh_import_test PRIVATE srcompare)
sr_test(ply_import_test ply_import_test.cpp)
sr_test(obj_stream_test obj_stream_test.cpp)

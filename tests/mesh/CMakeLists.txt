sr_test(mesh_import_test mesh_import_test.cpp)

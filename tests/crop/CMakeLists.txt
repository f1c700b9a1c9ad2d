# --crop: windows equal to the full render's pixels, and tiles merged by the tile script.
sr_test(crop_tests crop_test.cpp)
target_include_directories(crop_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../softgra)

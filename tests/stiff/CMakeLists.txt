# Stiff cases for both renderers: no NaN or infinity in any pixel, and the picture still right.
sr_test(stiff_tests stiff_test.cpp extremes_test.cpp)
target_include_directories(stiff_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../softgra)

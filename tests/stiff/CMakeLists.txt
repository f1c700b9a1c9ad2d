# Stiff cases for both renderers: no NaN or infinity in any pixel, and the picture still right.
sr_test(stiff_tests stiff_test.cpp extremes_test.cpp)

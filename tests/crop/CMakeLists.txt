# --crop: windows equal to the full render's pixels, and tiles merged by the tile script.
sr_test(crop_tests crop_test.cpp)

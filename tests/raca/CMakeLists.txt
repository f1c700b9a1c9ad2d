# raca: pixel values against the model and shadow rule computed in the tests
# (support/reference.h), antialiasing, ray numerics, and the cross-check with softgra.
sr_test(raca_tests shading_test.cpp antialias_test.cpp numerics_test.cpp)

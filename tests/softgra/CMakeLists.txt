# softgra: pixel values against the illumination model computed in the tests (support/reference.h),
# scan-conversion numerics, and the command line.
sr_test(softgra_tests shading_test.cpp coverage_test.cpp numerics_test.cpp cli_test.cpp)

# raca: pixel values against the model and shadow rule computed in the tests
# (support/reference.h), antialiasing, ray numerics, and the cross-check with softgra.
sr_test(raca_tests shading_test.cpp antialias_test.cpp numerics_test.cpp terminator_test.cpp bvh_test.cpp bvh_float_test.cpp
         exact_test_test.cpp sample_cache_test.cpp)
add_dependencies(raca_tests sphere)
# raca keeps a placed scene's copies as matrices: the same bits as the flattened scene, at any transform.
sr_test(raca_instance_tests instances_test.cpp bent_polygons_test.cpp)

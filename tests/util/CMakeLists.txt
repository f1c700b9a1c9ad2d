# The utilities: the worker pool, and what else the layer holds.
sr_test(util_test parallel_test.cpp memory_test.cpp fingerprint_test.cpp suggest_test.cpp error_echo_test.cpp)

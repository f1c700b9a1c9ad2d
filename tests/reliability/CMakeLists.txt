# What happens outside the grammar: full disks, file-size limits, signals, pipes and FIFOs,
# endless inputs, memory limits. Most tests run the programs in build/bin.
sr_test(reliability_test output_test.cpp input_test.cpp)
add_dependencies(reliability_test softgra raca lint)

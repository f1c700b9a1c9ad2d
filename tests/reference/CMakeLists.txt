# Reference renders of the bench and figure scenes, kept bit for bit (see make.sh).
add_executable(sr-image-hash image_hash.cpp)
target_link_libraries(sr-image-hash PRIVATE srapp)
sr_test(reference_test reference_test.cpp)
add_dependencies(reference_test softgra raca check donut cylinder sphere lathe sr-image-hash)

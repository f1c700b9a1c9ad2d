# Measurement programs; not tests. See docs/accuracy.md and docs/performance.md.
add_executable(sr-accuracy accuracy.cpp)
target_link_libraries(sr-accuracy PRIVATE srsoftgra srraca CLI11::CLI11)

# scene2obj: a scene flattened into one Wavefront OBJ mesh (docs/tools.md; bench/run.sh's f3d table).
add_executable(scene2obj main.cpp)
target_link_libraries(scene2obj PRIVATE srtools CLI11::CLI11)
install(TARGETS scene2obj RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

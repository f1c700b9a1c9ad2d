# scene2pov: a scene and its user file as an equivalent POV-Ray 3.7 scene (docs/performance.md).
add_executable(scene2pov main.cpp)
target_link_libraries(scene2pov PRIVATE srtools CLI11::CLI11)
install(TARGETS scene2pov RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Tests of the object generators (src/tools): their output parses, faces outward, has the
# documented facet counts and shared vertices, and bad arguments are refused; and the
# figure scenes built from them (scenes/) load and render.
sr_test(tools_test
  check_test.cpp
  revolve_tools_test.cpp
  lathe_test.cpp
  mesh_writer_test.cpp
  scenes_test.cpp
  scene2obj_test.cpp
  scene2pov_test.cpp)
target_link_libraries(tools_test PRIVATE srtools)
# The tests run the generators and the renderers in build/bin.
add_dependencies(tools_test check donut cylinder sphere lathe softgra raca scene2obj scene2pov)

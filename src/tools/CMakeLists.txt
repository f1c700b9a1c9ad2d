# The object generators of docs/tools.md, each a thin main over one small library (srtools):
# argument checks and exit codes, the shapes, the lathe's profile reader, the object writer.
add_library(srtools STATIC
  mesh_writer.cpp
  shapes.cpp
  profile.cpp
  tool_cli.cpp)
target_include_directories(srtools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# srgeometry for parse_color, parse_decimal, the lexer (profile files) and newell_normal.
target_link_libraries(srtools PUBLIC srgeometry srcli)

foreach(tool check donut cylinder sphere lathe)
  add_executable(${tool} ${tool}/main.cpp)
  target_link_libraries(${tool} PRIVATE srtools)
endforeach()

# The figure scenes (scenes/figN): generated objects next to copies of the hand-written
# scene and user files, in build/scenes/figN, made by scenes/generate.sh at build time.
set(SR_SCENES_SOURCE ${PROJECT_SOURCE_DIR}/scenes)
file(GLOB SR_SCENE_INPUTS CONFIGURE_DEPENDS
  ${SR_SCENES_SOURCE}/generate.sh
  ${SR_SCENES_SOURCE}/profiles/*.txt
  ${SR_SCENES_SOURCE}/fig*/scene.obj
  ${SR_SCENES_SOURCE}/fig*/user.txt)
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/scenes/generated.stamp
  COMMAND ${SR_SCENES_SOURCE}/generate.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/scenes
  COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_BINARY_DIR}/scenes/generated.stamp
  DEPENDS ${SR_SCENE_INPUTS} check donut cylinder sphere lathe
  COMMENT "Generating the figure scenes in ${CMAKE_BINARY_DIR}/scenes"
  VERBATIM)
add_custom_target(figure_scenes ALL DEPENDS ${CMAKE_BINARY_DIR}/scenes/generated.stamp)
add_subdirectory(scene2pov)
add_subdirectory(scene2obj)

# The lint tool: the checks as a library (the tests call them directly), and a thin main.
add_library(srlint STATIC
  recording_library.cpp
  polygon_checks.cpp
  edge_checks.cpp
  placement_checks.cpp
  user_file_checks.cpp
  lint_objects.cpp)
target_include_directories(srlint PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(srlint PUBLIC srgeometry)

add_executable(lint main.cpp)
target_link_libraries(lint PRIVATE srlint srcli)

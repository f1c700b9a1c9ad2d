find_package(GTest REQUIRED)

# The tests' support code, included as "support/NAME.h" by every suite: temporary files,
# running the programs, scenes and errors from strings (test_support.h, input_errors.h); the
# independent reference model (reference.h), shared scenes (scenes.h), in-process renders
# (render.h) and image assertions (image_checks.h).
add_library(srtestsupport STATIC
  support/test_support.cpp
  support/input_errors.cpp
  support/reference.cpp
  support/scenes.cpp
  support/render.cpp
  support/image_checks.cpp)
target_include_directories(srtestsupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(srtestsupport PUBLIC srsoftgra srraca srapp GTest::gtest)
target_compile_definitions(srtestsupport PUBLIC SR_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
                                                SR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# sr_test(NAME source...): one GoogleTest executable; each of its suites is one CTest test,
# run in one process (cmake/add_suites.cmake writes the list after every build).
# SR_FP_TRAP=1: a NaN or infinity made anywhere in a render stops the test (fp_flags.h).
function(sr_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE srtestsupport GTest::gtest_main)
  set(suites ${CMAKE_CURRENT_BINARY_DIR}/${name}_suites.cmake)
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -D EXE=$<TARGET_FILE:${name}> -D OUT=${suites} -D TIMEOUT=1200
            -P ${PROJECT_SOURCE_DIR}/tests/cmake/add_suites.cmake
    VERBATIM)
  # Read by CTest: the suites once the executable is built, else one test that says so.
  set(include ${CMAKE_CURRENT_BINARY_DIR}/${name}_include.cmake)
  file(WRITE ${include}
    "if(EXISTS [=[${suites}]=])\n  include([=[${suites}]=])\n"
    "else()\n  add_test([=[${name}_NOT_BUILT]=] [=[${name}_NOT_BUILT]=])\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${include})
endfunction()

foreach(part util scene softgra raca tools stiff mesh lint cli work crop reliability reference)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# cmake --install and find_package(softgra_raca) from another project. Not in a sanitizer
# build: the consumer project would link sanitized static libraries without the runtime.
if(NOT SR_SANITIZE AND NOT SR_TSAN)
  add_test(NAME Install.FindPackageAndRun
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(Install.FindPackageAndRun PROPERTIES TIMEOUT 300)
endif()

# docs/cli.md is generated from --help: fail when it is stale.
add_test(NAME Docs.CliMatchesHelp
         COMMAND bash -c "${PROJECT_SOURCE_DIR}/scripts/gen-cli-doc.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli.md && diff -u ${PROJECT_SOURCE_DIR}/docs/cli.md ${CMAKE_CURRENT_BINARY_DIR}/cli.md")

# The libraries are layers: no header or source includes one of a layer above its own.
add_test(NAME Layers.NoLowerLayerIncludesAHigherOne COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.sh ${PROJECT_SOURCE_DIR})
# Every tolerance is named in the numerics header, nowhere else.
add_test(NAME Numerics.TolerancesOnlyInTheNumericsHeader COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tolerances_test.sh ${PROJECT_SOURCE_DIR})

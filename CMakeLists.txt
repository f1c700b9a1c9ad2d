cmake_minimum_required(VERSION 3.25)
project(softgra_raca VERSION 0.1.0 LANGUAGES CXX)

# SOFTGRA and RACA: the 1987 KAIST scan-line and ray-casting simulators, rebuilt.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SR_BUILD_TESTS "Build the test suite" ON)

# -ffp-contract=off: no fused multiply-adds behind our back, so that an expression
# evaluated for two neighbouring polygons rounds the same way (watertight edges) and
# images are bit-identical across compilers' contraction choices.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(SR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
find_package(glm CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
# OpenImageIO's own CMake package is broken on Debian 12 (it names /usr/include/opencv4).
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

# The scene library: lexer, parser, object library, flattening, user file, camera,
# illumination, image output.
add_library(srscene
  src/scene/error.cpp
  src/scene/lexer.cpp
  src/scene/parser.cpp
  src/scene/library.cpp
  src/scene/flatten.cpp
  src/scene/user_file.cpp
  src/scene/camera.cpp
  src/scene/image.cpp
  src/scene/load.cpp
  src/scene/interpolate.cpp
  src/scene/mesh_import.cpp
  src/scene/hash.cpp
  src/render/stats.cpp
  src/render/progress.cpp)
target_include_directories(srscene PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(srscene PUBLIC glm::glm Threads::Threads PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(srscene PUBLIC SR_VERSION="${PROJECT_VERSION}")

# Image files are read and written by a module loaded at run time (src/image_io/module.h):
# OpenImageIO's ~260 shared libraries cost a program ~0.35 s of CPU to load, which a
# program that fails on its input, or a test that writes no image, should not pay.
add_library(sr_image_io MODULE src/image_io/module.cpp)
target_link_libraries(sr_image_io PRIVATE glm::glm PkgConfig::OIIO)
target_include_directories(sr_image_io PRIVATE ${PROJECT_SOURCE_DIR}/include)
set_target_properties(sr_image_io PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
                                             CXX_VISIBILITY_PRESET hidden)
set(SR_IMAGE_IO_DIR ${CMAKE_INSTALL_LIBDIR}/softgra_raca)
file(RELATIVE_PATH SR_IMAGE_IO_RELATIVE ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${SR_IMAGE_IO_DIR})
set_source_files_properties(src/scene/image.cpp PROPERTIES COMPILE_DEFINITIONS
  "SR_IMAGE_IO_NAME=\"libsr_image_io.so\";SR_IMAGE_IO_RELATIVE=\"${SR_IMAGE_IO_RELATIVE}\";SR_IMAGE_IO_INSTALLED=\"${CMAKE_INSTALL_PREFIX}/${SR_IMAGE_IO_DIR}/libsr_image_io.so\"")
add_dependencies(srscene sr_image_io)

# Image differences (RMSE, PSNR, heat maps) through OpenImageIO's ImageBufAlgo, for the
# comparison and accuracy programs and the tests.
add_library(srcompare src/scene/image_compare.cpp)
target_link_libraries(srcompare PUBLIC srscene PRIVATE PkgConfig::OIIO)

# Optional: Assimp lets both renderers (and the import tool) read Wavefront OBJ, PLY, STL.
option(SR_WITH_ASSIMP "Read other mesh formats through Assimp, when it is installed" ON)
if(SR_WITH_ASSIMP)
  find_package(assimp CONFIG QUIET)
endif()
if(SR_WITH_ASSIMP AND assimp_FOUND)
  target_link_libraries(srscene PRIVATE assimp::assimp)
  target_compile_definitions(srscene PRIVATE SR_HAVE_ASSIMP)
  message(STATUS "mesh import: Assimp ${assimp_VERSION}")
  set(SR_HAVE_ASSIMP TRUE)
else()
  set(SR_HAVE_ASSIMP FALSE)
  message(STATUS "mesh import: off (no Assimp)")
endif()

add_library(srsoftgra src/softgra/scanline.cpp)
target_link_libraries(srsoftgra PUBLIC srscene)
add_library(srraca src/raca/tracer.cpp src/raca/raycast.cpp)
target_link_libraries(srraca PUBLIC srscene)

add_library(srcli src/render/cli.cpp)
target_link_libraries(srcli PUBLIC srscene CLI11::CLI11)

add_executable(softgra src/softgra/main.cpp)
target_link_libraries(softgra PRIVATE srsoftgra srcli)
add_executable(raca src/raca/main.cpp)
target_link_libraries(raca PRIVATE srraca srcli)

add_executable(compare-renderers src/compare/main.cpp)
target_link_libraries(compare-renderers PRIVATE srsoftgra srraca srcompare CLI11::CLI11)

add_subdirectory(src/tools)
add_subdirectory(bench)

add_executable(import src/import/main.cpp)
target_link_libraries(import PRIVATE srtools)
add_executable(lint src/lint/main.cpp src/lint/checks.cpp)
target_link_libraries(lint PRIVATE srscene CLI11::CLI11)

# cmake --install: the programs, the libraries and headers with a CMake package
# (find_package(softgra_raca) gives softgra_raca::srscene, ::srsoftgra, ::srraca), the scenes.
install(TARGETS softgra raca compare-renderers import lint check donut cylinder sphere lathe RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS sr_image_io LIBRARY DESTINATION ${SR_IMAGE_IO_DIR})
install(TARGETS srscene srsoftgra srraca EXPORT softgra_raca_targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/sr DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/softgra_raca/scenes)
install(EXPORT softgra_raca_targets NAMESPACE softgra_raca::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/softgra_raca)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/softgra_racaConfig.cmake.in
  ${CMAKE_BINARY_DIR}/softgra_racaConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/softgra_raca)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/softgra_racaConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/softgra_racaConfig.cmake ${CMAKE_BINARY_DIR}/softgra_racaConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/softgra_raca)

if(SR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

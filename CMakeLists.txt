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
option(SR_TSAN "Build with ThreadSanitizer (apart from SR_SANITIZE: the two do not mix)" OFF)
option(SR_BUILD_TESTS "Build the test suite" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(SR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SR_TSAN)
  if(SR_SANITIZE)
    message(FATAL_ERROR "SR_TSAN and SR_SANITIZE cannot be combined")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

include(GNUInstallDirs)
find_package(glm CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
# OpenImageIO's own CMake package is broken on Debian 12 (it names /usr/include/opencv4).
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

# The libraries, by layer; each uses only those above it in this list (docs/architecture.md,
# and tests/layers_test.sh checks the #include lines):
#   srutil      errors, images, limits, memory, statistics, progress, threads, FP flags
#   srfile      the file layer: lexer, parser, object library, user file, mesh import
#   srgeometry  the geometry layer: flattened scene, camera, illumination
#   srsoftgra, srraca  the two renderers
#   srapp, srcompare, srcli, srtools  the application layer: loading, image files, command lines
add_library(srutil
  src/util/atomic_file.cpp
  src/util/big_array.cpp
  src/util/error.cpp
  src/util/fingerprint.cpp
  src/util/memory.cpp
  src/util/parallel.cpp
  src/util/stats.cpp
  src/util/suggest.cpp
  src/util/progress.cpp)
target_include_directories(srutil PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(srutil PUBLIC glm::glm Threads::Threads)
target_compile_definitions(srutil PUBLIC SR_VERSION="${PROJECT_VERSION}")
# -ffp-contract=off: no fused multiply-adds behind our back, so that an expression
# evaluated for two neighbouring polygons rounds the same way (watertight edges) and
# images are bit-identical across compilers' contraction choices. PUBLIC, so that code
# compiled against the installed headers (the inline camera and illumination functions)
# gets it too.
target_compile_options(srutil PUBLIC -ffp-contract=off)

add_library(srfile
  src/file/lexer.cpp
  src/file/parser.cpp
  src/file/library.cpp
  src/file/vertex_index.cpp
  src/file/user_file.cpp
  src/file/mesh_import.cpp
  src/file/obj_reader.cpp
  src/file/ply_reader.cpp
  src/file/stl_reader.cpp
  src/file/read_objects.cpp
  src/file/input.cpp)
target_link_libraries(srfile PUBLIC srutil)

add_library(srgeometry
  src/geometry/flatten.cpp
  src/geometry/placed_scene.cpp
  src/geometry/polygon_shape.cpp
  src/geometry/camera.cpp
  src/geometry/interpolate.cpp
  src/geometry/vertex_normals.cpp
  src/geometry/hash.cpp)
target_link_libraries(srgeometry PUBLIC srfile)

# Optional: Assimp lets both renderers (and the import tool) read Wavefront OBJ, PLY, STL.
option(SR_WITH_ASSIMP "Read other mesh formats through Assimp, when it is installed" ON)
if(SR_WITH_ASSIMP)
  find_package(assimp CONFIG QUIET)
endif()
if(SR_WITH_ASSIMP AND assimp_FOUND)
  target_link_libraries(srfile PRIVATE assimp::assimp)
  target_compile_definitions(srfile PRIVATE SR_HAVE_ASSIMP)
  message(STATUS "mesh import: Assimp ${assimp_VERSION}")
  set(SR_HAVE_ASSIMP TRUE)
else()
  set(SR_HAVE_ASSIMP FALSE)
  message(STATUS "mesh import: off (no Assimp)")
endif()

add_library(srsoftgra src/softgra/scanline.cpp src/softgra/setup.cpp src/softgra/vertex_shading.cpp src/softgra/prepare.cpp src/softgra/clip.cpp src/softgra/order.cpp
            src/softgra/band.cpp)
target_link_libraries(srsoftgra PUBLIC srgeometry)
add_library(srraca src/raca/bvh.cpp src/raca/bvh_build.cpp src/raca/tracer.cpp src/raca/instances.cpp src/raca/instance_build.cpp src/raca/views.cpp src/raca/raycast.cpp)
target_link_libraries(srraca PUBLIC srgeometry)

# The application layer. Image files are read and written by a module loaded at run time
# (src/image_io/module.h): OpenImageIO's ~260 shared libraries cost a program ~0.35 s of
# CPU to load, which a program that fails on its input, or a test that writes no image,
# should not pay.
add_library(sr_image_io MODULE src/image_io/module.cpp)
target_link_libraries(sr_image_io PRIVATE PkgConfig::OIIO)
set_target_properties(sr_image_io PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
                                             CXX_VISIBILITY_PRESET hidden)
# The module and the loader carry one build identifier (random per build tree, with the
# version and the boundary's own text), so that a module from another build is refused.
if(NOT SR_BUILD_TREE_ID)
  string(RANDOM LENGTH 16 ALPHABET 0123456789abcdef SR_BUILD_TREE_ID)
  set(SR_BUILD_TREE_ID ${SR_BUILD_TREE_ID} CACHE INTERNAL "Identifies this build tree")
endif()
file(MD5 ${PROJECT_SOURCE_DIR}/src/image_io/module.h SR_IMAGE_IO_ABI_HASH)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS src/image_io/module.h)
set(SR_BUILD_ID "${PROJECT_VERSION}-${SR_BUILD_TREE_ID}-${SR_IMAGE_IO_ABI_HASH}")
target_compile_definitions(sr_image_io PRIVATE SR_BUILD_ID="${SR_BUILD_ID}")
set(SR_IMAGE_IO_DIR ${CMAKE_INSTALL_LIBDIR}/softgra_raca)
file(RELATIVE_PATH SR_IMAGE_IO_RELATIVE ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${SR_IMAGE_IO_DIR})
set_source_files_properties(src/app/image_module.cpp PROPERTIES COMPILE_DEFINITIONS
  "SR_BUILD_ID=\"${SR_BUILD_ID}\";SR_IMAGE_IO_NAME=\"libsr_image_io.so\";SR_IMAGE_IO_RELATIVE=\"${SR_IMAGE_IO_RELATIVE}\";SR_IMAGE_IO_INSTALLED=\"${CMAKE_INSTALL_PREFIX}/${SR_IMAGE_IO_DIR}/libsr_image_io.so\"")

# Loading both files of a scene, image files: PNG (deflated with zlib) and PNM encoded
# here, the other formats through the module.
add_library(srapp src/app/load.cpp src/app/image_file.cpp src/app/image_module.cpp src/app/image_encoders.cpp)
target_link_libraries(srapp PUBLIC srgeometry PRIVATE ${CMAKE_DL_LIBS})
find_package(ZLIB QUIET)
if(ZLIB_FOUND)
  target_sources(srapp PRIVATE src/app/png_encoder.cpp)
  target_link_libraries(srapp PRIVATE ZLIB::ZLIB)
  target_compile_definitions(srapp PRIVATE SR_HAVE_ZLIB)
  message(STATUS "PNG output: our own encoder, zlib ${ZLIB_VERSION_STRING}")
  set(SR_HAVE_ZLIB TRUE)
else()
  message(STATUS "PNG output: through OpenImageIO (no zlib)")
  set(SR_HAVE_ZLIB FALSE)
endif()
add_dependencies(srapp sr_image_io)

# Image differences (RMSE, PSNR, heat maps) through OpenImageIO's ImageBufAlgo, for the
# comparison and accuracy programs and the tests.
add_library(srcompare src/app/image_compare.cpp)
target_link_libraries(srcompare PUBLIC srapp PRIVATE PkgConfig::OIIO)

# The renderers' shared command line (CLI11; its header is not installed).
add_library(srcli src/app/command_line.cpp src/app/cli.cpp)
target_link_libraries(srcli PUBLIC srapp CLI11::CLI11)

add_executable(softgra src/cmd/softgra.cpp)
target_link_libraries(softgra PRIVATE srsoftgra srcli)
add_executable(raca src/cmd/raca.cpp)
target_link_libraries(raca PRIVATE srraca srcli)

add_executable(compare-renderers src/cmd/compare_renderers.cpp)
target_link_libraries(compare-renderers PRIVATE srsoftgra srraca srcompare srcli)

add_subdirectory(src/tools)
add_subdirectory(bench)

add_executable(import src/cmd/import.cpp)
target_link_libraries(import PRIVATE srtools)
add_subdirectory(src/lint)

# cmake --install: the programs, the libraries and headers with a CMake package
# (find_package(softgra_raca) gives softgra_raca::srutil, ::srfile, ::srgeometry, ::srsoftgra,
# ::srraca, ::srapp), the scenes, and the documents the programs' --help names (docs/*.md,
# in share/doc/softgra_raca). The command-line headers (CLI11) are the programs' own.
install(TARGETS softgra raca compare-renderers import lint check donut cylinder sphere lathe scene2obj scene2pov
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md" PATTERN "*.png")
install(TARGETS sr_image_io LIBRARY DESTINATION ${SR_IMAGE_IO_DIR})
install(TARGETS srutil srfile srgeometry srsoftgra srraca srapp EXPORT softgra_raca_targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/sr DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        PATTERN cli.h EXCLUDE PATTERN command_line.h EXCLUDE)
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

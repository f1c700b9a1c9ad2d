# Measurement programs; not tests. See docs/accuracy.md and docs/performance.md.
add_executable(sr-accuracy accuracy.cpp)
target_link_libraries(sr-accuracy PRIVATE srsoftgra srraca srcompare CLI11::CLI11)

# Side-by-side programs of docs/performance.md, each built only when its peer is installed
# (bench/install-bench-deps.sh installs them): the project builds without any of them.
find_package(embree 3 CONFIG QUIET)
if(embree_FOUND)
  add_executable(embree_rays embree_rays.cpp)
  target_link_libraries(embree_rays PRIVATE srraca srapp CLI11::CLI11 embree)
  message(STATUS "bench: embree_rays (Embree ${embree_VERSION})")
else()
  message(STATUS "bench: embree_rays off (no Embree 3)")
endif()

pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
if(OSMESA_FOUND)
  add_executable(osmesa_gouraud osmesa_gouraud.cpp)
  target_link_libraries(osmesa_gouraud PRIVATE srsoftgra srcompare CLI11::CLI11 PkgConfig::OSMESA)
  message(STATUS "bench: osmesa_gouraud (OSMesa ${OSMESA_VERSION})")
else()
  message(STATUS "bench: osmesa_gouraud off (no OSMesa)")
endif()

find_package(benchmark CONFIG QUIET)
if(benchmark_FOUND)
  add_executable(sr-micro micro.cpp)
  target_link_libraries(sr-micro PRIVATE srsoftgra srraca benchmark::benchmark)
  message(STATUS "bench: sr-micro (Google Benchmark ${benchmark_VERSION})")
else()
  message(STATUS "bench: sr-micro off (no Google Benchmark)")
endif()

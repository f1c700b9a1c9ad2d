sr_test(cli_conventions_test conventions_test.cpp)
# Reads the images' metadata through OpenImageIO itself.
target_link_libraries(cli_conventions_test PRIVATE PkgConfig::OIIO)

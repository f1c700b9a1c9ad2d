sr_test(cli_conventions_test conventions_test.cpp every_program_test.cpp)
# Reads the images' metadata through OpenImageIO itself.
target_link_libraries(cli_conventions_test PRIVATE PkgConfig::OIIO srcli)
add_dependencies(cli_conventions_test softgra raca check donut cylinder sphere lathe import lint scene2pov scene2obj compare-renderers)

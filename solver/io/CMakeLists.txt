# si_io: case files, material files, VTK writers, CSV and JSON. Everything that touches a file.
add_library(si_io STATIC)
add_library(si::io ALIAS si_io)
target_link_libraries(si_io PUBLIC si::solver fmt::fmt nlohmann_json::nlohmann_json
                                   tomlplusplus::tomlplusplus ${VTK_LIBRARIES}
                            PRIVATE si::warnings)
file(GLOB SI_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(si_io PRIVATE ${SI_IO_SOURCES})

# si_driver: case -> meshes -> model -> time loop -> writers. Used by the CLI and the desktop app.
add_library(si_driver STATIC)
add_library(si::driver ALIAS si_driver)
file(GLOB SI_DRIVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(si_driver PRIVATE ${SI_DRIVER_SOURCES})
si_export_folder(si_driver driver driver)
target_link_libraries(si_driver PUBLIC si::results si::case si::meshing PRIVATE fmt::fmt si::warnings)

# si_meshing: Gmsh geometry builders and the conversion of Gmsh meshes into solver arrays.
add_library(si_meshing STATIC)
add_library(si::meshing ALIAS si_meshing)
file(GLOB SI_MESHING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(si_meshing PRIVATE ${SI_MESHING_SOURCES})
si_export_folder(si_meshing meshing meshing)
target_link_libraries(si_meshing PUBLIC si::solver PRIVATE gmsh::gmsh fmt::fmt si::warnings)

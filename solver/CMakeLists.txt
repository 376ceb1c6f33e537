# si_solver: the physics. Never links Qt, VTK or Gmsh (STYLE 13): it links only Eigen and OpenMP,
# and cmake/si_check_includes.cmake stops the configure step when a source includes more.
add_library(si_solver STATIC)
add_library(si::solver ALIAS si_solver)
target_include_directories(si_solver PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                            $<INSTALL_INTERFACE:include/softimpact>)
target_link_libraries(si_solver PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE $<BUILD_INTERFACE:si::warnings>)

# Each module folder adds its own sources (target_sources), so modules never edit this file.
add_subdirectory(core)
add_subdirectory(euler)
add_subdirectory(shell)
add_subdirectory(coupling)



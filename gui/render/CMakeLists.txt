# si_render: Qt-free off-screen VTK renderer shared by `softimpact render` and the desktop app.
add_library(si_render STATIC)
add_library(si::render ALIAS si_render)
file(GLOB SI_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(si_render PRIVATE ${SI_RENDER_SOURCES})
si_export_folder(si_render gui/render render)
target_link_libraries(si_render PUBLIC si::results ${VTK_LIBRARIES} PRIVATE fmt::fmt si::warnings)
vtk_module_autoinit(TARGETS si_render MODULES ${VTK_LIBRARIES})

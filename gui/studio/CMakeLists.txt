# softimpact-studio: the Qt6 desktop app. The view draws pixels rendered by si_render off-screen.
set(CMAKE_AUTOMOC ON)
file(GLOB SI_STUDIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER SI_STUDIO_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(si_studio STATIC ${SI_STUDIO_SOURCES})
# moc only needs Qt: do not wait for the libraries si_studio links (faster, and independent of them).
set_target_properties(si_studio PROPERTIES AUTOGEN_ORIGIN_DEPENDS OFF)
si_export_folder(si_studio gui/studio studio)
target_link_libraries(si_studio PUBLIC si::render si::driver Qt6::Widgets Qt6::OpenGLWidgets
                                       Qt6::Charts Qt6::Concurrent Qt6::Svg PRIVATE fmt::fmt si::warnings)
add_executable(softimpact-studio main.cpp)
target_link_libraries(softimpact-studio PRIVATE si_studio si::warnings)
install(TARGETS softimpact-studio RUNTIME DESTINATION bin)

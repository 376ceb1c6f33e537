# si_keyword: LS-DYNA keyword decks, both ways (docs/keyword.md). Outside the solver: it reads and
# writes cases through si_case and builds the meshes the driver would (driver/model.hpp).
add_library(si_keyword STATIC)
add_library(si::keyword ALIAS si_keyword)
file(GLOB SI_KEYWORD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(si_keyword PRIVATE ${SI_KEYWORD_SOURCES})
si_export_folder(si_keyword keyword keyword)
target_link_libraries(si_keyword PUBLIC si::driver si::case PRIVATE fmt::fmt si::warnings)

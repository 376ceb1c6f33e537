# si_case: case and material files (toml++), the data folder and the file utilities (atomic
# writes) that both io libraries use. si_results: what a run writes and reads back (VTK XML,
# CSV, JSON). Neither holds physics; the solver never links them.
add_library(si_case STATIC)
add_library(si::case ALIAS si_case)
si_export_folder(si_case io/case io/case)
target_link_libraries(si_case PUBLIC si::solver fmt::fmt tomlplusplus::tomlplusplus
                              PRIVATE si::warnings)
file(GLOB SI_CASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/case/*.cpp)
target_sources(si_case PRIVATE ${SI_CASE_SOURCES})

add_library(si_results STATIC)
add_library(si::results ALIAS si_results)
si_export_folder(si_results io/results io/results)
target_link_libraries(si_results PUBLIC si::case fmt::fmt nlohmann_json::nlohmann_json
                                 ${VTK_LIBRARIES} PRIVATE si::warnings)
file(GLOB SI_RESULTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/results/*.cpp)
target_sources(si_results PRIVATE ${SI_RESULTS_SOURCES})

# Checkpoints are bound to the product version and the source revision (io/results/checkpoint.hpp).
find_package(Git QUIET)
set(SI_REVISION "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE SI_REVISION
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/results/checkpoint.cpp PROPERTIES
  COMPILE_DEFINITIONS "SI_PRODUCT_VERSION=\"${PROJECT_VERSION}+${SI_REVISION}\"")

find_package(GTest REQUIRED)
include(GoogleTest)

# si_add_test(<name> LABEL unit|verification|validation|gui SOURCES ... [LIBS ...] [TIMEOUT s])
# One executable per module and label; every gtest case becomes a ctest test with that label.
function(si_add_test name)
  cmake_parse_arguments(T "" "LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main GTest::gmock
                                        fmt::fmt si::warnings)
  target_compile_definitions(${name} PRIVATE SI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             SI_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT}
                       DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(meshing)
add_subdirectory(euler)
add_subdirectory(shell)
add_subdirectory(render)
add_subdirectory(cli)
if(SI_BUILD_GUI)
  add_subdirectory(gui)
endif()

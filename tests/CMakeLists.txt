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
  # SI_RESOURCE_DIR: tests read the source tree's resources/ directly (programs use data_dir()).
  target_compile_definitions(${name} PRIVATE SI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             SI_BINARY_DIR="${PROJECT_BINARY_DIR}"
                                             SI_RESOURCE_DIR="${SI_RESOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT}
                       DISCOVERY_TIMEOUT 60)
endfunction()

# si_module_tests(<module> LIBS ...): tests/<module>/unit_*.cpp, verification_*.cpp,
# validation_*.cpp and gui_*.cpp become one executable per label, si_tests_<module>_<label>.
# Helper sources shared by a module's tests go in tests/<module>/support_*.cpp.
function(si_module_tests module)
  cmake_parse_arguments(M "" "" "LIBS" ${ARGN})
  file(GLOB support CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support_*.cpp)
  foreach(label unit verification validation gui)
    file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${label}_*.cpp)
    if(srcs)
      si_add_test(si_tests_${module}_${label} LABEL ${label} SOURCES ${srcs} ${support}
                  LIBS ${M_LIBS})
    endif()
  endforeach()
endfunction()

add_subdirectory(core)
add_subdirectory(layout)
add_subdirectory(io)
add_subdirectory(meshing)
add_subdirectory(euler)
add_subdirectory(shell)
add_subdirectory(coupling)
add_subdirectory(driver)
add_subdirectory(keyword)
add_subdirectory(render)
add_subdirectory(cli)
if(SI_BUILD_GUI)
  add_subdirectory(gui)
endif()

# The layout rules of docs/architecture.md, checked by ctest (label unit): the solver's include
# rule (also a configure-time check) and the size limits, each also shown to catch a planted
# violation (tests/layout/planted, never compiled).
set(check_includes ${PROJECT_SOURCE_DIR}/cmake/si_check_includes.cmake)
add_test(NAME Layout.SolverIncludeRuleHolds
         COMMAND ${CMAKE_COMMAND} -DSI_CHECK_ROOT=${PROJECT_SOURCE_DIR}/solver -P ${check_includes})
add_test(NAME Layout.IncludeCheckCatchesAPlantedViolation
         COMMAND ${CMAKE_COMMAND} -DSI_CHECK_ROOT=${CMAKE_CURRENT_SOURCE_DIR}/planted/solver
                 -P ${check_includes})
set_tests_properties(Layout.IncludeCheckCatchesAPlantedViolation PROPERTIES
                     PASS_REGULAR_EXPRESSION "planted\\.hpp: #include <vtkActor\\.h>")

find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(check_sizes ${PROJECT_SOURCE_DIR}/scripts/check-sizes.py)
add_test(NAME Layout.SizeLimitsHold COMMAND Python3::Interpreter ${check_sizes}
                                           --root ${PROJECT_SOURCE_DIR})
add_test(NAME Layout.SizeCheckCatchesAPlantedFunction
         COMMAND Python3::Interpreter ${check_sizes} --root ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/planted)
set_tests_properties(Layout.SizeCheckCatchesAPlantedFunction PROPERTIES
                     PASS_REGULAR_EXPRESSION "planted_long\\.cpp:6: function too_long has 103 lines")
set_tests_properties(Layout.SolverIncludeRuleHolds Layout.IncludeCheckCatchesAPlantedViolation
                     Layout.SizeLimitsHold Layout.SizeCheckCatchesAPlantedFunction
                     PROPERTIES LABELS unit)

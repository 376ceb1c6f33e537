# The layout rules of docs/architecture.md, checked by ctest (label unit): the solver's include
# rule (also a configure-time check) and the size limits, each also shown to catch a planted
# violation (never compiled: tests/layout/planted, and a long function written at configure time).
set(check_includes ${PROJECT_SOURCE_DIR}/cmake/si_check_includes.cmake)
add_test(NAME Layout.SolverIncludeRuleHolds
         COMMAND ${CMAKE_COMMAND} -DSI_CHECK_ROOT=${PROJECT_SOURCE_DIR}/solver -P ${check_includes})
add_test(NAME Layout.IncludeCheckCatchesAPlantedViolation
         COMMAND ${CMAKE_COMMAND} -DSI_CHECK_ROOT=${CMAKE_CURRENT_SOURCE_DIR}/planted/solver
                 -P ${check_includes})
set_tests_properties(Layout.IncludeCheckCatchesAPlantedViolation PROPERTIES
                     PASS_REGULAR_EXPRESSION "planted\\.hpp: #include <vtkActor\\.h>")

# The planted long function is written at configure time (a 103-line function in a committed
# file would itself break the rule the check enforces).
set(planted_long ${CMAKE_CURRENT_BINARY_DIR}/planted/planted_long.cpp)
set(body "// Planted violation for the size check (never compiled): a 103-line function.\n\n")
string(APPEND body "namespace planted {\n\nint too_long(int x) {\n")
foreach(i RANGE 99)
  string(APPEND body "  x += ${i};\n")
endforeach()
string(APPEND body "  return x;\n}\n\n} // namespace planted\n")
file(WRITE ${planted_long} "${body}")

find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(check_sizes ${PROJECT_SOURCE_DIR}/scripts/check-sizes.py)
add_test(NAME Layout.SizeLimitsHold COMMAND Python3::Interpreter ${check_sizes}
                                           --root ${PROJECT_SOURCE_DIR})
add_test(NAME Layout.SizeCheckCatchesAPlantedFunction
         COMMAND Python3::Interpreter ${check_sizes} --root ${PROJECT_SOURCE_DIR} ${planted_long})
set_tests_properties(Layout.SizeCheckCatchesAPlantedFunction PROPERTIES
                     PASS_REGULAR_EXPRESSION "planted_long\\.cpp:5: function too_long has 103 lines")
set_tests_properties(Layout.SolverIncludeRuleHolds Layout.IncludeCheckCatchesAPlantedViolation
                     Layout.SizeLimitsHold Layout.SizeCheckCatchesAPlantedFunction
                     PROPERTIES LABELS unit)

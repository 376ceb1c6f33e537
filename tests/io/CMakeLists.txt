si_module_tests(io LIBS si::results)

# Real ParaView opens two fresh runs (scripts/paraview-check.sh, tests/io/paraview_check.py).
# Label `paraview`, outside the default unit|verification|gui set: CI has no ParaView. Skips (77)
# when no pvpython is found; `scripts/paraview-check.sh --install-only` unpacks one privately
# (SI_PARAVIEW_PREFIX).
if(TARGET softimpact)
  add_test(NAME si_io_paraview_check
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/paraview-check.sh --no-install --softimpact
                   $<TARGET_FILE:softimpact> --work ${CMAKE_CURRENT_BINARY_DIR}/paraview_check)
  set_tests_properties(si_io_paraview_check PROPERTIES LABELS paraview SKIP_RETURN_CODE 77
                                                       TIMEOUT 900)
endif()

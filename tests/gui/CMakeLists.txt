si_module_tests(gui LIBS si_studio Qt6::Test)
# The threshold study test resumes a search cancelled in the app with `softimpact threshold`.
target_compile_definitions(si_tests_gui_gui PRIVATE SI_CLI_EXE="$<TARGET_FILE:softimpact>")
add_dependencies(si_tests_gui_gui softimpact)

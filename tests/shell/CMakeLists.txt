si_module_tests(shell LIBS si::solver si::io si::meshing)

si_module_tests(euler LIBS si::solver si::io si::meshing)

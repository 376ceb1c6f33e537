si_module_tests(meshing LIBS si::meshing si::results)

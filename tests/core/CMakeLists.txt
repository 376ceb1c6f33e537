si_module_tests(core LIBS si::solver)

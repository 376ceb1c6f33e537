si_module_tests(shell LIBS si::solver)

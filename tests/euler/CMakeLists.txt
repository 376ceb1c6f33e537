si_module_tests(euler LIBS si::driver)

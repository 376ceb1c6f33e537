si_module_tests(coupling LIBS si::driver)

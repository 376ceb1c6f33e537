si_module_tests(driver LIBS si::driver)

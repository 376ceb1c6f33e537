si_module_tests(gui LIBS si_studio Qt6::Test)

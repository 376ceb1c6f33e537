si_module_tests(io LIBS si::io)

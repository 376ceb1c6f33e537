si_module_tests(render LIBS si::render si::results)

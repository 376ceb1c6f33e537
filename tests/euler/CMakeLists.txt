# The Euler solver's own tests link the solver only; runs through the driver are in tests/driver.
si_module_tests(euler LIBS si::solver)

# The coupling's own tests link the solver only; coupled runs through the driver are in
# tests/driver.
si_module_tests(coupling LIBS si::solver)

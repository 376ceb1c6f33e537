# Tests of the gui module (see si_add_test in tests/CMakeLists.txt).

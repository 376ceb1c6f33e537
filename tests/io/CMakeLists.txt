# Tests of the io module (see si_add_test in tests/CMakeLists.txt).

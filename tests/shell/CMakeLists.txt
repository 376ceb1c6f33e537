# Tests of the shell module (see si_add_test in tests/CMakeLists.txt).

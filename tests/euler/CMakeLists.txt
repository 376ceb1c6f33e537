# Tests of the euler module (see si_add_test in tests/CMakeLists.txt).

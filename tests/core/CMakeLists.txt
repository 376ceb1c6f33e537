# Tests of the core module (see si_add_test in tests/CMakeLists.txt).

# Tests of the cli module (see si_add_test in tests/CMakeLists.txt).

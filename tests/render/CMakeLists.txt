# Tests of the render module (see si_add_test in tests/CMakeLists.txt).

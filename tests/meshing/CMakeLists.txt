# Tests of the meshing module (see si_add_test in tests/CMakeLists.txt).

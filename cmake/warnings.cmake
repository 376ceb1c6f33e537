add_library(si_warnings INTERFACE)
add_library(si::warnings ALIAS si_warnings)
target_compile_options(si_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local
                                             -Wno-unknown-pragmas)
# GCC 12 reports false -Wrestrict warnings inside libstdc++'s std::string at -O2/-O3 (GCC bug
# 105329); they point at library code, not ours.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(si_warnings INTERFACE -Wno-restrict)
endif()

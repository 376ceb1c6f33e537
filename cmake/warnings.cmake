add_library(si_warnings INTERFACE)
add_library(si::warnings ALIAS si_warnings)
target_compile_options(si_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local
                                             -Wno-unknown-pragmas)

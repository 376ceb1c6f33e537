# libFuzzer targets for the case and material readers (issue 13). Clang only: the fuzz preset
# builds everything with -fsanitize=fuzzer-no-link,address,undefined (coverage in the readers)
# and links these with -fsanitize=fuzzer. ctest label `fuzz` runs each for SI_FUZZ_SECONDS over
# a corpus seeded from resources/ (scripts/fuzz.sh).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SI_BUILD_FUZZ needs clang (cmake --preset fuzz)")
endif()
set(SI_FUZZ_SECONDS 60 CACHE STRING "seconds each fuzz test runs")
foreach(target case material)
  add_executable(si_fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(si_fuzz_${target} PRIVATE si::case)
  target_compile_definitions(si_fuzz_${target} PRIVATE SI_RESOURCE_DIR="${SI_RESOURCE_DIR}")
  target_link_options(si_fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus_${target})
  file(MAKE_DIRECTORY ${corpus})
  if(target STREQUAL "case")
    file(GLOB seeds ${SI_RESOURCE_DIR}/cases/*.toml)
  else()
    file(GLOB seeds ${SI_RESOURCE_DIR}/materials/*.toml)
  endif()
  file(COPY ${seeds} DESTINATION ${corpus})
  add_test(NAME si_fuzz_${target}
           COMMAND si_fuzz_${target} -max_total_time=${SI_FUZZ_SECONDS} -timeout=10 ${corpus}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(si_fuzz_${target} PROPERTIES LABELS fuzz TIMEOUT 900)
endforeach()

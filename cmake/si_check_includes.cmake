# The solver's include rule (docs/architecture.md): a source under solver/{core,euler,shell,coupling}
# includes only other solver headers ("core/...", "euler/...", "shell/...", "coupling/..."), the
# standard library, OpenMP (<omp.h>) and Eigen. Never io, driver, VTK, Qt, Gmsh, toml++, JSON or fmt.
#
# Configure time: include() this file and call si_check_solver_includes(<solver dir>); a violation
# stops the configure step. Script mode (tests): cmake -DSI_CHECK_ROOT=<dir> -P si_check_includes.cmake
function(si_check_solver_includes root)
  set(srcs "")
  foreach(module core euler shell coupling)
    file(GLOB_RECURSE found ${root}/${module}/*.hpp ${root}/${module}/*.cpp ${root}/${module}/*.h)
    list(APPEND srcs ${found})
  endforeach()
  set(violations "")
  foreach(f IN LISTS srcs)
    file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include")
    foreach(line IN LISTS lines)
      if(line MATCHES "#[ \t]*include[ \t]*\"([^\"]+)\"")
        set(inc "${CMAKE_MATCH_1}")
        if(NOT inc MATCHES "^(core|euler|shell|coupling)/")
          list(APPEND violations "${f}: #include \"${inc}\"")
        endif()
      elseif(line MATCHES "#[ \t]*include[ \t]*<([^>]+)>")
        set(inc "${CMAKE_MATCH_1}")
        if(NOT inc MATCHES "^([a-z_0-9]+|omp\\.h|Eigen/.*)$")
          list(APPEND violations "${f}: #include <${inc}>")
        endif()
      endif()
    endforeach()
  endforeach()
  if(violations)
    list(JOIN violations "\n  " text)
    message(FATAL_ERROR "solver include rule broken (solver/ may include only solver/, the "
                        "standard library, OpenMP and Eigen):\n  ${text}")
  endif()
endfunction()

if(CMAKE_SCRIPT_MODE_FILE AND DEFINED SI_CHECK_ROOT)
  si_check_solver_includes(${SI_CHECK_ROOT})
  message(STATUS "solver include rule holds under ${SI_CHECK_ROOT}")
endif()

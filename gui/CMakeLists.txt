add_subdirectory(render)
if(SI_BUILD_GUI)
  add_subdirectory(studio)
endif()

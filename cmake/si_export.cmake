# si_export_folder(<target> <folder> <include path>): the target's include root is a folder in
# the build tree that holds only a link named <include path> to <folder> of the sources. So
# "driver/run.hpp" resolves for the targets that link si_driver and for no one else: a target
# exports its own folder, never the repository root (docs/architecture.md).
function(si_export_folder target folder include_path)
  set(root ${PROJECT_BINARY_DIR}/include/${target})
  get_filename_component(parent ${root}/${include_path} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${root}/${include_path} SYMBOLIC)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${root}>)
endfunction()

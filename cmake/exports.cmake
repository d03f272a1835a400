# mimic_export_headers(target folder): `target` exports the headers of `folder` (a path from the
# repository root, e.g. learn/dmp) and nothing else. Its include directory holds a single link,
#   <build>/include/<target>/<folder> -> <repository>/<folder>,
# so `#include "learn/dmp/rollout.hpp"` resolves only in targets that link mimic_dmp (directly or
# through a PUBLIC dependency), and a header of a layer above fails to compile: the layers are
# held by the build, not by review (docs/conventions.md#layers).
function(mimic_export_headers target folder)
  set(root ${CMAKE_BINARY_DIR}/include/${target})
  get_filename_component(parent ${root}/${folder} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  if(NOT IS_SYMLINK ${root}/${folder})
    file(CREATE_LINK ${MIMIC_ROOT}/${folder} ${root}/${folder} SYMBOLIC)
  endif()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "EXECUTABLE")
    target_include_directories(${target} PRIVATE ${root})
  else()
    target_include_directories(${target} PUBLIC ${root})
  endif()
endfunction()

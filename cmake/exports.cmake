# mimic_export_headers(target folder [FILES a.hpp ...]): `target` exports the headers of `folder`
# (a path from the repository root, e.g. learn/dmp) and nothing else. Its include directory holds
#   <build>/include/<target>/<folder> -> <repository>/<folder>,
# so `#include "learn/dmp/rollout.hpp"` resolves only in targets that link mimic_dmp (directly or
# through a PUBLIC dependency), and a header of a layer above fails to compile: the layers are
# held by the build, not by review (docs/conventions.md#layers).
# A folder whose sub-folders are targets of their own (core/ has core/json, core/geometry...) must
# not show them through its link: there <build>/include/<target>/<folder> is a real folder holding
# one link per header of the folder itself (found again whenever a header is added), or per name
# in FILES when one folder's headers belong to two targets (storage/: the interface, open_store).
function(mimic_export_headers target folder)
  cmake_parse_arguments(export "" "" "FILES" ${ARGN})
  set(root ${CMAKE_BINARY_DIR}/include/${target})
  set(link ${root}/${folder})
  get_filename_component(parent ${link} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  file(GLOB own_targets LIST_DIRECTORIES false ${MIMIC_ROOT}/${folder}/*/CMakeLists.txt)
  if(export_FILES OR own_targets)
    if(NOT export_FILES)
      file(GLOB export_FILES CONFIGURE_DEPENDS RELATIVE ${MIMIC_ROOT}/${folder}
           ${MIMIC_ROOT}/${folder}/*.hpp ${MIMIC_ROOT}/${folder}/*.h)
    endif()
    if(IS_SYMLINK ${link})
      file(REMOVE ${link})  # a link to the whole folder, from a build made before it had sub-targets
    endif()
    file(REMOVE_RECURSE ${link})  # links only: a header removed from the folder goes from here too
    file(MAKE_DIRECTORY ${link})
    foreach(header ${export_FILES})
      file(CREATE_LINK ${MIMIC_ROOT}/${folder}/${header} ${link}/${header} SYMBOLIC)
    endforeach()
  elseif(NOT IS_SYMLINK ${link})
    file(CREATE_LINK ${MIMIC_ROOT}/${folder} ${link} SYMBOLIC)
  endif()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "EXECUTABLE")
    target_include_directories(${target} PRIVATE ${root})
  elseif(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(${target} INTERFACE ${root})
  else()
    target_include_directories(${target} PUBLIC ${root})
  endif()
endfunction()

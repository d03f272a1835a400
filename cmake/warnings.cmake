# mimic_warnings(target): the project's warning set, -Werror when MIMIC_WERROR is on.
function(mimic_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)
  if(MIMIC_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

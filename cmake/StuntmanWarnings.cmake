# Warning flags of ../shared/STYLE.md for our own targets; dependencies are included as SYSTEM.
function(stuntman_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  if(STUNTMAN_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

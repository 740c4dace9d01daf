# Warnings for our own targets only; third-party include directories are added as SYSTEM.
function(iastudio_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(IASTUDIO_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# The project's own code builds with -Wall -Wextra -Werror (generated kernels included).
function(bikedyn_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
endfunction()

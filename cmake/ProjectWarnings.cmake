# The project's own code builds with -Wall -Wextra (generated kernels included), and with
# -Werror when BIKEDYN_WERROR is on (CI turns it on; a user's newer compiler may warn more).
option(BIKEDYN_WERROR "Treat compiler warnings as errors" OFF)
function(bikedyn_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra $<$<BOOL:${BIKEDYN_WERROR}>:-Werror>)
endfunction()

# All dependencies come from Debian 12 packages (see README.md for the apt-get line).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac>=1.8)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)

# Debian's SUNDIALSConfig.cmake drags in optional back-ends (HYPRE, PETSc, KLU) that a
# minimal install lacks, so the few SUNDIALS libraries used are found directly.
find_path(SUNDIALS_INCLUDE_DIR cvode/cvode.h REQUIRED)
foreach(lib cvode nvecserial sunmatrixdense sunlinsoldense sunnonlinsolfixedpoint)
  find_library(SUNDIALS_${lib}_LIBRARY sundials_${lib} REQUIRED)
  add_library(SUNDIALS::${lib} UNKNOWN IMPORTED)
  set_target_properties(SUNDIALS::${lib} PROPERTIES
    IMPORTED_LOCATION ${SUNDIALS_${lib}_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${SUNDIALS_INCLUDE_DIR})
endforeach()

find_path(KAINJOW_MUSTACHE_INCLUDE_DIR kainjow/mustache.hpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# FMUs of every unconstrained model (a generated/<m>/fmu/ folder): an FMI 2.0 FMU (Model
# Exchange and Co-Simulation) and an FMI 3.0 Co-Simulation FMU, written to
#   build/fmus/fmi2/<m>.fmu   modelDescription.xml, binaries/<platform>/<m>.so, sources/
#   build/fmus/fmi3/<m>.fmu   the same, and sources/buildDescription.xml
# by the target `fmus` (part of the default build: the tests load them).
#
# The archive's sources/ folder is what the shared library is built from: the wrapper of
# this folder, the generated stepper, kernels (copied as .c: they are C99) and tables, and the
# model's glue fmu_model.h. So the binary of the archive is the proof that its sources build
# with a C compiler alone. The two archives of a model hold byte-identical copies of everything
# but the FMI wrapper (fmu2.c or fmu3.c) and its header: those shared sources are compiled
# once, from the FMI 2.0 archive's copies, into an object library that both binaries link
# (compiling them twice cost CI minutes for the same objects).
set(BIKEDYN_FMU_DIR ${PROJECT_BINARY_DIR}/fmus CACHE INTERNAL "where the FMUs are written")
set(BIKEDYN_FMU_STAGE ${PROJECT_BINARY_DIR}/fmus/stage CACHE INTERNAL "the FMUs' unpacked trees")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  set(fmi3_platform x86_64-linux)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "aarch64|arm64")
  set(fmi3_platform aarch64-linux)
else()
  set(fmi3_platform ${CMAKE_SYSTEM_PROCESSOR}-linux)
endif()
if(CMAKE_SIZEOF_VOID_P EQUAL 8)
  set(fmi2_platform linux64)
else()
  set(fmi2_platform linux32)
endif()
set(BIKEDYN_FMI2_PLATFORM ${fmi2_platform} CACHE INTERNAL "")
set(BIKEDYN_FMI3_PLATFORM ${fmi3_platform} CACHE INTERNAL "")

set(BIKEDYN_FMU_MODELS "")
set(all_fmus "")
foreach(m ${BIKEDYN_MODELS})
  set(gen ${PROJECT_SOURCE_DIR}/generated/${m})
  if(NOT EXISTS ${gen}/fmu/fmu_model.h)
    continue()  # a constrained model: no FMU
  endif()
  list(APPEND BIKEDYN_FMU_MODELS ${m})
  # Kernel and table sources (.cpp in the C subset), the stepper, the headers.
  file(GLOB kernel_cpp LIST_DIRECTORIES false CONFIGURE_DEPENDS ${gen}/${m}_*.cpp)
  list(SORT kernel_cpp)
  foreach(version 2 3)
    set(stage ${BIKEDYN_FMU_STAGE}/fmi${version}/${m})
    set(src ${stage}/sources)
    set(copied "")
    set(copy_commands "")
    # name in the archive <- file in the repository
    set(pairs
        "fmu${version}.c=${CMAKE_CURRENT_SOURCE_DIR}/fmu${version}.c"
        "fmu_core.c=${CMAKE_CURRENT_SOURCE_DIR}/fmu_core.c"
        "fmu_core.h=${CMAKE_CURRENT_SOURCE_DIR}/fmu_core.h"
        "bikedyn_fmi${version}.h=${CMAKE_CURRENT_SOURCE_DIR}/bikedyn_fmi${version}.h"
        "fmu_model.h=${gen}/fmu/fmu_model.h"
        "${m}.h=${gen}/${m}.h"
        "${m}_stepper.h=${gen}/${m}_stepper.h"
        "${m}_stepper.c=${gen}/${m}_stepper.c")
    foreach(k ${kernel_cpp})
      get_filename_component(base ${k} NAME_WE)
      list(APPEND pairs "${base}.c=${k}")
    endforeach()
    if(version EQUAL 3)
      list(APPEND pairs "buildDescription.xml=${gen}/fmu/fmi3/buildDescription.xml")
    endif()
    set(depends "")
    foreach(pair ${pairs})
      string(REGEX REPLACE "=.*" "" name "${pair}")
      string(REGEX REPLACE "^[^=]*=" "" file "${pair}")
      add_custom_command(OUTPUT ${src}/${name}
                         COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${src}/${name}
                         DEPENDS ${file} VERBATIM)
      list(APPEND copied ${src}/${name})
    endforeach()
    add_custom_command(OUTPUT ${stage}/modelDescription.xml
                       COMMAND ${CMAKE_COMMAND} -E copy_if_different ${gen}/fmu/fmi${version}/modelDescription.xml
                               ${stage}/modelDescription.xml
                       DEPENDS ${gen}/fmu/fmi${version}/modelDescription.xml VERBATIM)
    # Sources and headers: the headers are copied before anything compiles.
    set(c_sources ${copied})
    list(FILTER c_sources INCLUDE REGEX "\\.[ch]$")
    # The version-independent sources (kernels, tables, stepper, fmu_core) and the wrapper.
    set(shared_sources ${c_sources})
    list(FILTER shared_sources EXCLUDE REGEX "/(fmu${version}\\.c|bikedyn_fmi${version}\\.h)$")
    set(wrapper_sources ${c_sources})
    list(FILTER wrapper_sources INCLUDE REGEX "/(fmu${version}\\.c|bikedyn_fmi${version}\\.h)$")
    set(objects bikedyn_fmu_objects_${m})
    if(version EQUAL 2)
      add_library(${objects} OBJECT ${shared_sources})
      target_include_directories(${objects} PRIVATE ${src})
      set_target_properties(${objects} PROPERTIES
        POSITION_INDEPENDENT_CODE ON C_STANDARD 99 C_EXTENSIONS OFF C_VISIBILITY_PRESET hidden)
      bikedyn_warnings(${objects})
    endif()
    set(target bikedyn_fmu${version}_${m})
    # The FMI 3.0 archive's copies of the shared sources are listed too, marked as headers so
    # that they are copied but not compiled: its staged tree is complete before it is archived.
    add_library(${target} MODULE ${wrapper_sources} $<TARGET_OBJECTS:${objects}>)
    if(version EQUAL 3)
      target_sources(${target} PRIVATE ${shared_sources})
      set_source_files_properties(${shared_sources} PROPERTIES HEADER_FILE_ONLY ON)
    else()
      set(shared_headers ${shared_sources})
      list(FILTER shared_headers INCLUDE REGEX "\\.h$")
      target_sources(${target} PRIVATE ${shared_headers})
    endif()
    target_include_directories(${target} PRIVATE ${src})
    target_link_libraries(${target} PRIVATE m)
    if(version EQUAL 2)
      set(platform ${fmi2_platform})
    else()
      set(platform ${fmi3_platform})
    endif()
    # Only the FMI functions are exported (they say so in bikedyn_fmi<version>.h); the kernels,
    # the stepper and the wrapper's own functions are hidden, so that two FMUs loaded into one
    # process do not bind to each other's symbols.
    set_target_properties(${target} PROPERTIES
      OUTPUT_NAME ${m} PREFIX "" C_STANDARD 99 C_EXTENSIONS OFF C_VISIBILITY_PRESET hidden
      LIBRARY_OUTPUT_DIRECTORY ${stage}/binaries/${platform})
    # Every symbol resolved at link time (libm, libc), so that a missing one fails the build and
    # not a host's dlopen; not under the sanitizers (scripts/sanitize.sh), whose runtime the
    # host program brings.
    if(NOT CMAKE_C_FLAGS MATCHES "-fsanitize")
      target_link_options(${target} PRIVATE -Wl,--no-undefined)
    endif()
    bikedyn_warnings(${target})
    set(fmu ${BIKEDYN_FMU_DIR}/fmi${version}/${m}.fmu)
    set(archive_sources "")
    foreach(c ${copied})
      file(RELATIVE_PATH rel ${stage} ${c})
      list(APPEND archive_sources ${rel})
    endforeach()
    add_custom_command(OUTPUT ${fmu}
                       COMMAND ${CMAKE_COMMAND} -E make_directory ${BIKEDYN_FMU_DIR}/fmi${version}
                       COMMAND ${CMAKE_COMMAND} -E rm -f ${fmu}
                       COMMAND ${CMAKE_COMMAND} -E tar cf ${fmu} --format=zip modelDescription.xml
                               binaries/${platform}/${m}${CMAKE_SHARED_MODULE_SUFFIX} ${archive_sources}
                       WORKING_DIRECTORY ${stage}
                       DEPENDS ${target} ${stage}/modelDescription.xml ${copied}
                       COMMENT "FMU ${fmu}" VERBATIM)
    list(APPEND all_fmus ${fmu})
  endforeach()
endforeach()
set(BIKEDYN_FMU_MODELS ${BIKEDYN_FMU_MODELS} CACHE INTERNAL "models with FMUs")
add_custom_target(fmus ALL DEPENDS ${all_fmus})

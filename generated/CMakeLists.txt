# Every model folder written by bikegen carries a model.cmake that defines
# bikedyn_model_<name>. This file is written by hand; the folders are generated.
file(GLOB model_files LIST_DIRECTORIES false CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/model.cmake)
set(BIKEDYN_MODELS "")
foreach(f ${model_files})
  include(${f})
  get_filename_component(dir ${f} DIRECTORY)
  get_filename_component(name ${dir} NAME)
  bikedyn_warnings(bikedyn_model_${name})
  list(APPEND BIKEDYN_MODELS ${name})
endforeach()
set(BIKEDYN_MODELS ${BIKEDYN_MODELS} PARENT_SCOPE)

# Parameter facts declared once in the generator (the benchmark bicycle's parameters, the
# bicycle tyre's data file fields), as plain C99 headers: header only, nothing to link.
add_library(bikedyn_parameter_tables INTERFACE)
target_include_directories(bikedyn_parameter_tables INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/parameter_tables)

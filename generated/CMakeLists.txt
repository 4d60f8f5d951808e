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

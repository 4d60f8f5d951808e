# Cross-compiles a generated model folder for a Cortex-M7 with its double-precision FPU
# (arm-none-eabi-gcc, -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard), run as `cmake -P` by
# ctest (issue 10, point 3: the kernels of a real-time loop on a microcontroller):
#   - every source compiles as C99 with -Wall -Wextra -Werror -Wdouble-promotion (no float
#     arithmetic promoted by accident), -O2;
#   - no object calls the software floating-point routines (__aeabi_d*, __aeabi_f2d, ...):
#     double arithmetic runs on the FPU;
#   - no object refers to anything but the C maths library and the block copies and fills
#     a freestanding C compiler may emit (memset, memcpy, memmove): no malloc, no printf;
#   - the objects link into an executable against newlib's libm (every maths function resolves);
#   - the size of the model's code and read-only data is printed (arm-none-eabi-size);
#   - the model's plain-C stepper (<model>_stepper.c, for an unconstrained model) is among the
#     sources: its code size, the largest stack frame of its functions and of all functions
#     (-fstack-usage; a frame that is not static, i.e. depends on run-time sizes, fails), and
#     sizeof(<model>_stepper) are printed.
#   -DARM_CC=<arm-none-eabi-gcc> -DDIR=<generated/model> -DWORK=<scratch folder>
cmake_minimum_required(VERSION 3.25)
foreach(v ARM_CC DIR WORK)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "cortex_m7.cmake: -D${v}=... is required")
  endif()
endforeach()
get_filename_component(model ${DIR} NAME)
get_filename_component(bin ${ARM_CC} DIRECTORY)
string(REGEX REPLACE "gcc$" "" prefix ${ARM_CC})
set(cpu -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard -mthumb)
set(flags -std=c99 -pedantic -Wall -Wextra -Werror -Wdouble-promotion -O2 -ffunction-sections -fdata-sections
          -fstack-usage)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

file(GLOB sources ${DIR}/*.cpp ${DIR}/*.c)
list(LENGTH sources n)
if(n EQUAL 0)
  message(FATAL_ERROR "no sources in ${DIR}")
endif()
set(objects "")
set(stepper_object "")
foreach(src ${sources})
  get_filename_component(name ${src} NAME_WE)
  get_filename_component(file ${src} NAME)
  execute_process(COMMAND ${ARM_CC} ${cpu} ${flags} -I${DIR} -x c -c ${src} -o ${WORK}/${name}.o
                  WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${file} does not compile for the Cortex-M7:\n${err}")
  endif()
  list(APPEND objects ${WORK}/${name}.o)
  if(name STREQUAL "${model}_stepper")
    set(stepper_object ${WORK}/${name}.o)
  endif()
endforeach()

# Stack use (-fstack-usage writes <object>.su: "file:line:col:function bytes kind"): the
# largest frame of every function, and of the stepper's.
function(largest_frame su_files out_bytes out_function)
  set(best 0)
  set(best_fn "")
  foreach(su ${su_files})
    file(STRINGS ${su} lines)
    foreach(line ${lines})
      # (A function may be a clone the compiler made, e.g. f.constprop or f.isra.)
      if(NOT line MATCHES "^[^\t]*:([A-Za-z_0-9.]+)\t([0-9]+)\t([a-z,]+)$")
        message(FATAL_ERROR "${su}: unexpected stack usage line '${line}'")
      endif()
      if(NOT CMAKE_MATCH_3 STREQUAL "static")
        message(FATAL_ERROR "${CMAKE_MATCH_1} has a stack frame that is not static (${CMAKE_MATCH_3})")
      endif()
      if(CMAKE_MATCH_2 GREATER best)
        set(best ${CMAKE_MATCH_2})
        set(best_fn ${CMAKE_MATCH_1})
      endif()
    endforeach()
  endforeach()
  set(${out_bytes} ${best} PARENT_SCOPE)
  set(${out_function} ${best_fn} PARENT_SCOPE)
endfunction()
file(GLOB su_files ${WORK}/*.su)
largest_frame("${su_files}" frame frame_fn)
message(STATUS "${model}: largest stack frame ${frame} bytes (${frame_fn})")
if(stepper_object)
  largest_frame(${WORK}/${model}_stepper.su stepper_frame stepper_fn)
  # sizeof(<model>_stepper) for this target: the size of an object of that type, read back
  # from the object file's symbol table.
  file(WRITE ${WORK}/stepper_size.c "#include \"${model}_stepper.h\"\n${model}_stepper stepper_size_probe;\n")
  execute_process(COMMAND ${ARM_CC} ${cpu} ${flags} -fno-common -I${DIR} -c ${WORK}/stepper_size.c
                          -o ${WORK}/stepper_size.obj RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${model}_stepper.h does not compile for the Cortex-M7:\n${err}")
  endif()
  execute_process(COMMAND ${prefix}nm -S --radix=d ${WORK}/stepper_size.obj OUTPUT_VARIABLE probe)
  string(REGEX MATCH "[0-9]+ ([0-9]+) [A-Za-z] stepper_size_probe" _ "${probe}")
  if(NOT CMAKE_MATCH_1)
    message(FATAL_ERROR "cannot read sizeof(${model}_stepper) from:\n${probe}")
  endif()
  math(EXPR struct_size "${CMAKE_MATCH_1}")
  execute_process(COMMAND ${prefix}size ${stepper_object} OUTPUT_VARIABLE ssize)
  string(REGEX MATCH "\n[ \t]*([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)" _ "${ssize}")
  message(STATUS "${model}_stepper: text ${CMAKE_MATCH_1} bytes; largest stack frame ${stepper_frame} bytes "
                 "(${stepper_fn}); sizeof(${model}_stepper) ${struct_size} bytes")
endif()

# What the objects need from outside: C maths only, no software floating point.
execute_process(COMMAND ${prefix}nm -u ${objects} OUTPUT_VARIABLE undefined RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${prefix}nm failed on the objects of ${model}")
endif()
string(REGEX MATCHALL "U [A-Za-z_0-9]+" refs "${undefined}")
list(TRANSFORM refs REPLACE "^U " "")
list(REMOVE_DUPLICATES refs)
# What one object takes from another (the stepper calls the kernels) is not from outside.
execute_process(COMMAND ${prefix}nm -g --defined-only ${objects} OUTPUT_VARIABLE defined_out)
string(REGEX MATCHALL " [A-Za-z] [A-Za-z_0-9]+" defined "${defined_out}")
list(TRANSFORM defined REPLACE "^ [A-Za-z] " "")
if(defined)
  list(REMOVE_ITEM refs ${defined})
endif()
set(maths sin cos tan asin acos atan atan2 sqrt exp log pow fabs hypot sinh cosh tanh copysign fmax fmin floor ceil)
foreach(r ${refs})
  if(r MATCHES "^__aeabi_(d|f2d|d2f|i2d|ui2d|l2d)")
    message(FATAL_ERROR "${model}: the objects call the software floating-point routine ${r}: double arithmetic "
                        "does not run on the FPU")
  endif()
  list(FIND maths ${r} found)
  if(found EQUAL -1 AND NOT r MATCHES "^(memset|memcpy|memmove|__aeabi_(memset|memclr|memcpy|memmove)[48]?)$")
    message(FATAL_ERROR "${model}: the objects refer to '${r}', which is not a C maths function: a kernel must "
                        "need nothing but <math.h>")
  endif()
endforeach()

# The objects link against newlib (every object kept: --whole-archive).
file(WRITE ${WORK}/main.c "int main(void) { return 0; }\n")
execute_process(COMMAND ${prefix}ar rcs ${WORK}/lib${model}.a ${objects} RESULT_VARIABLE rc)
execute_process(COMMAND ${ARM_CC} ${cpu} -O2 --specs=nosys.specs ${WORK}/main.c
                        -Wl,--whole-archive ${WORK}/lib${model}.a -Wl,--no-whole-archive -lm -o ${WORK}/${model}.elf
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${model}: the objects do not link for the Cortex-M7:\n${err}")
endif()
execute_process(COMMAND ${prefix}size -t ${objects} OUTPUT_VARIABLE sizes)
string(REGEX MATCH "\n[ \t]*([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)[^\n]*\\(TOTALS\\)" _ "${sizes}")
message(STATUS "${model}: ${n} sources for the Cortex-M7 (FPv5-D16, hard float): text ${CMAKE_MATCH_1} bytes, "
               "data ${CMAKE_MATCH_2}, bss ${CMAKE_MATCH_3}; maths used: ${refs}")

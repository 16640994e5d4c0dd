# cmake -DIMAGE=ELF -DSIZE=arm-none-eabi-size -DNM=arm-none-eabi-nm -P check_image.cmake
# Writes ELF.size (text, data, bss: what the flash and RAM figures of docs/embedded.md read) and
# fails when the image links what a module's firmware must not have: exception handling, RTTI,
# std::string, stdio's printf, or the heap (malloc; operator new).
execute_process(COMMAND ${SIZE} -A -d ${IMAGE} OUTPUT_FILE ${IMAGE}.size RESULT_VARIABLE r)
if(r)
  message(FATAL_ERROR "check_image: ${SIZE} failed on ${IMAGE}")
endif()
execute_process(COMMAND ${NM} -C ${IMAGE} OUTPUT_VARIABLE symbols RESULT_VARIABLE r)
if(r)
  message(FATAL_ERROR "check_image: ${NM} failed on ${IMAGE}")
endif()
set(forbidden "__cxa_throw" "__cxa_begin_catch" "__gxx_personality" "_Unwind_Resume" "typeinfo for" "std::__cxx11::basic_string"
    " malloc$" " _malloc_r$" " operator new" " printf$" " _printf_r$" " _vfprintf_r$" " _svfprintf_r$")
set(found "")
string(REPLACE "\n" ";" lines "${symbols}")
foreach(line ${lines})
  foreach(f ${forbidden})
    if(line MATCHES "${f}")
      string(APPEND found "  ${line}\n")
    endif()
  endforeach()
endforeach()
if(found)
  message(FATAL_ERROR "check_image: ${IMAGE} links what the firmware must not use:\n${found}")
endif()

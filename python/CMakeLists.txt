# The Python module mrm_ftc (pybind11 + NumPy), built with the interpreter's own pybind11.
pybind11_add_module(mrm_ftc_python MODULE
  src/module.cpp src/input_error.cpp src/scenario_arg.cpp src/simulate.cpp src/simulator.cpp src/controllers.cpp src/campaign.cpp
  src/reproduce.cpp src/python_controller.cpp src/benchmark.cpp)
set_target_properties(mrm_ftc_python PROPERTIES OUTPUT_NAME mrm_ftc LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(mrm_ftc_python PRIVATE mrm mrm_warnings)
# The stubs beside the module, in the build tree and installed.
add_custom_command(TARGET mrm_ftc_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/mrm_ftc.pyi ${CMAKE_CURRENT_BINARY_DIR}/mrm_ftc.pyi)

# Installed into the site directory that the interpreter searches under the install prefix
# (the default prefix /usr/local: /usr/local/lib/python3.X/dist-packages on Debian), else the
# standard layout lib/python3.X/site-packages (e.g. the user site under --prefix ~/.local).
execute_process(COMMAND ${Python3_EXECUTABLE} -c [=[
import os, sys, sysconfig
prefix = os.path.normpath(sys.argv[1])
found = [p for p in sys.path if p.startswith(prefix + os.sep) and p.endswith("-packages")]
path = found[0] if found else sysconfig.get_path("platlib", "posix_prefix", vars={"base": prefix, "platbase": prefix})
print(os.path.relpath(path, prefix))
]=] ${CMAKE_INSTALL_PREFIX} OUTPUT_VARIABLE MRM_PYTHON_SITE_REL OUTPUT_STRIP_TRAILING_WHITESPACE)
set(MRM_PYTHON_INSTALL_DIR "${MRM_PYTHON_SITE_REL}" CACHE STRING "Where mrm_ftc is installed, relative to the install prefix")
install(TARGETS mrm_ftc_python LIBRARY DESTINATION ${MRM_PYTHON_INSTALL_DIR})
install(FILES mrm_ftc.pyi DESTINATION ${MRM_PYTHON_INSTALL_DIR})

if(MRM_BUILD_TESTS)
  # pytest with the interpreter the module was built for; the module from the build tree.
  add_test(NAME python_tests
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES TIMEOUT 1200
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};MRM_SOURCE_DIR=${PROJECT_SOURCE_DIR};MRM_FTC_CLI=$<TARGET_FILE:mrm-ftc>;MPLBACKEND=Agg")
endif()

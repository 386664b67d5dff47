# The Python module `hdisim` (docs/python.md): the pybind11 extension _hdisim, built
# from the framework's static libraries, and the package around it. In the build
# tree it is build/python/hdisim (PYTHONPATH=build/python); installed, it goes to
# HDISIM_PYTHON_INSTALL_DIR/hdisim. Either way it finds the built-in plugins by a
# path relative to itself (_plugin_dir.py, generated here for each layout).
option(HDISIM_BUILD_PYTHON "Build the Python module hdisim (needs pybind11-dev, python3-dev)" ON)
if(NOT HDISIM_BUILD_PYTHON)
  return()
endif()
# An extension loaded into an uninstrumented python3 cannot carry ASan (its runtime
# must come first in the process): the sanitizer build has no module (docs/reliability.md).
if(CMAKE_BUILD_TYPE STREQUAL "Sanitize" OR HDISIM_FUZZ)
  message(STATUS "hdisim Python module: skipped in the ${CMAKE_BUILD_TYPE} build (sanitizers)")
  return()
endif()
# Debian's python3 (with numpy, pytest, meshio) unless told otherwise: a pyenv or
# virtualenv python3 earlier on PATH may lack them.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the hdisim module is built for")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "hdisim Python module: skipped, pybind11 not found (apt install pybind11-dev python3-dev)")
  return()
endif()
message(STATUS "hdisim Python module: for ${Python_EXECUTABLE} (Python ${Python_VERSION})")

set(HDISIM_PYTHON_BUILD_DIR ${CMAKE_BINARY_DIR}/python)
set(HDISIM_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where the hdisim package is installed, relative to the prefix (Debian's python3 reads lib/python3/dist-packages)")

file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no LTO (its serial-link warning, and minutes of link time on 2 cores).
pybind11_add_module(hdisim_python MODULE NO_EXTRAS ${binding_sources})
target_link_libraries(hdisim_python PRIVATE hdisim_results hdisim_sections hdisim_config hdisim_plugin)
set_target_properties(hdisim_python PROPERTIES
  OUTPUT_NAME _hdisim
  LIBRARY_OUTPUT_DIRECTORY ${HDISIM_PYTHON_BUILD_DIR}/hdisim)
add_dependencies(hdisim_python hdisim_builtin_plugins)

# The package's Python files, copied at build time so that edits show up in the build tree.
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hdisim/*.py)
set(copied)
foreach(f ${package_files})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${HDISIM_PYTHON_BUILD_DIR}/hdisim/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy ${f} ${HDISIM_PYTHON_BUILD_DIR}/hdisim/${name}
                     DEPENDS ${f} VERBATIM)
  list(APPEND copied ${HDISIM_PYTHON_BUILD_DIR}/hdisim/${name})
endforeach()
add_custom_target(hdisim_python_package ALL DEPENDS ${copied})
add_dependencies(hdisim_python hdisim_python_package)

# The built-in plugin folder relative to the package, for the build tree and the install.
file(RELATIVE_PATH HDISIM_PLUGIN_REL ${HDISIM_PYTHON_BUILD_DIR}/hdisim ${HDISIM_PLUGIN_BUILD_DIR})
configure_file(plugin_dir.py.in ${HDISIM_PYTHON_BUILD_DIR}/hdisim/_plugin_dir.py @ONLY)
file(RELATIVE_PATH HDISIM_PLUGIN_REL /prefix/${HDISIM_PYTHON_INSTALL_DIR}/hdisim /prefix/${HDISIM_PLUGIN_INSTALL_DIR})
configure_file(plugin_dir.py.in ${CMAKE_CURRENT_BINARY_DIR}/install/_plugin_dir.py @ONLY)

# The installed module finds libhdisim_sdk.so in its own prefix.
file(RELATIVE_PATH sdk_rel /prefix/${HDISIM_PYTHON_INSTALL_DIR}/hdisim /prefix/${CMAKE_INSTALL_LIBDIR})
set_target_properties(hdisim_python PROPERTIES INSTALL_RPATH "$ORIGIN/${sdk_rel}")
install(TARGETS hdisim_python LIBRARY DESTINATION ${HDISIM_PYTHON_INSTALL_DIR}/hdisim)
install(FILES ${package_files} ${CMAKE_CURRENT_BINARY_DIR}/install/_plugin_dir.py
        DESTINATION ${HDISIM_PYTHON_INSTALL_DIR}/hdisim)

# The pytest files of tests/python, one ctest each (Python.<file>), with this build's
# module, CLI and plugins.
if(HDISIM_BUILD_TESTS)
  file(GLOB pytest_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/python/test_*.py)
  foreach(f ${pytest_files})
    get_filename_component(name ${f} NAME_WE)
    string(REGEX REPLACE "^test_" "" name ${name})
    add_test(NAME Python.${name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${f}
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties(Python.${name} PROPERTIES TIMEOUT 300 ENVIRONMENT
      "PYTHONPATH=${HDISIM_PYTHON_BUILD_DIR};HDISIM_BIN=$<TARGET_FILE:hdisim>;HDISIM_SOURCE_DIR=${CMAKE_SOURCE_DIR};HDISIM_PLUGIN_PATH=")
  endforeach()
  # ParaView's own reader on the XDMF files, where ParaView is installed (Debian's
  # paraview and python3-paraview, ~1 GB: not among the bootstrap's packages).
  find_program(HDISIM_PVPYTHON pvpython)
  if(HDISIM_PVPYTHON)
    add_test(NAME Python.paraview
             COMMAND ${HDISIM_PVPYTHON} --force-offscreen-rendering ${CMAKE_SOURCE_DIR}/tests/python/paraview_check.py)
    set_tests_properties(Python.paraview PROPERTIES TIMEOUT 300 ENVIRONMENT
      "HDISIM_BIN=$<TARGET_FILE:hdisim>;HDISIM_SOURCE_DIR=${CMAKE_SOURCE_DIR};HDISIM_PLUGIN_PATH=")
  endif()
endif()

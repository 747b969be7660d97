# The Python package `lipwalk`: the compiled core _lipwalk (pybind11) and the pure-Python part
# (lipwalk/*.py), laid out together in <build>/python/lipwalk so that PYTHONPATH=<build>/python
# imports it from the build tree; `cmake --install` puts the same folder in
# P/lib/python3/dist-packages (Debian's layout for python3 packages).

# Debian's interpreter: its numpy, dask and pytest are Debian packages (the python3 first on
# PATH may be another one without them).
set(LIPWALK_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is for")
set(PYTHON_EXECUTABLE ${LIPWALK_PYTHON_EXECUTABLE} CACHE FILEPATH "" FORCE)
set(Python_EXECUTABLE ${LIPWALK_PYTHON_EXECUTABLE} CACHE FILEPATH "" FORCE)
# pybind11's CMake package requires the interpreter's headers (python3-dev), which pybind11-dev
# does not pull in: without them, no module rather than a failed configure.
execute_process(COMMAND ${LIPWALK_PYTHON_EXECUTABLE} -c
  "import sysconfig; print(sysconfig.get_paths()['include'], end='')"
  OUTPUT_VARIABLE python_include RESULT_VARIABLE python_result ERROR_QUIET)
if(NOT python_result EQUAL 0 OR NOT EXISTS "${python_include}/Python.h")
  message(STATUS "lipwalk: no ${LIPWALK_PYTHON_EXECUTABLE} with its headers (Debian python3-dev): "
    "no Python module")
  return()
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "lipwalk: pybind11 not found (Debian pybind11-dev): no Python module")
  return()
endif()

set(package_dir "${CMAKE_CURRENT_BINARY_DIR}/lipwalk")
pybind11_add_module(_lipwalk lipwalk_module.cc)
target_link_libraries(_lipwalk PRIVATE lipwalk_app)
target_compile_options(_lipwalk PRIVATE -Wall -Wextra)
set_target_properties(_lipwalk PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${package_dir}")

file(GLOB package_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/lipwalk/*.py")
set(package_copies)
foreach(source ${package_sources})
  get_filename_component(name "${source}" NAME)
  add_custom_command(OUTPUT "${package_dir}/${name}"
    COMMAND ${CMAKE_COMMAND} -E copy_if_different "${source}" "${package_dir}/${name}"
    DEPENDS "${source}" COMMENT "lipwalk: python/lipwalk/${name}")
  list(APPEND package_copies "${package_dir}/${name}")
endforeach()
add_custom_target(lipwalk_python_package ALL DEPENDS ${package_copies})
add_dependencies(_lipwalk lipwalk_python_package)

set(LIPWALK_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
  "where `cmake --install` puts the package, relative to the prefix")
install(TARGETS _lipwalk LIBRARY DESTINATION "${LIPWALK_PYTHON_INSTALL_DIR}/lipwalk")
install(FILES ${package_sources} DESTINATION "${LIPWALK_PYTHON_INSTALL_DIR}/lipwalk")

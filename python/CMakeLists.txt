# The Python module `flotilla` (docs/python.md): pybind11 (Debian's pybind11-dev) against
# Debian's Python 3 (/usr/bin/python3, where python3-numpy is; a python3 found first on
# PATH may lack it). Built into build/python/flotilla (PYTHONPATH=build/python), installed
# into <prefix>/lib/python3/dist-packages/flotilla.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 REQUIRED CONFIG)
set(FLOTILLA_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "")

file(GLOB FLOTILLA_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_flotilla MODULE NO_EXTRAS ${FLOTILLA_PYTHON_SOURCES})
flotilla_unity_build(_flotilla)
target_link_libraries(_flotilla PRIVATE flotilla_blocks flotilla_framework flotilla_warnings)
set(FLOTILLA_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/flotilla)
set_target_properties(_flotilla PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${FLOTILLA_PYTHON_DIR}
                      INSTALL_RPATH "$ORIGIN/../../..")

# The package's Python files, copied next to the module whenever they change.
file(GLOB FLOTILLA_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/flotilla/*.py)
set(copied)
foreach(source ${FLOTILLA_PYTHON_FILES})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${FLOTILLA_PYTHON_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${FLOTILLA_PYTHON_DIR}/${name}
                     DEPENDS ${source} COMMENT "Copying python/flotilla/${name}")
  list(APPEND copied ${FLOTILLA_PYTHON_DIR}/${name})
endforeach()
add_custom_target(flotilla_python_files ALL DEPENDS ${copied})
add_dependencies(_flotilla flotilla_python_files)

set(FLOTILLA_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/flotilla
    CACHE STRING "where cmake --install puts the Python package (relative to the prefix)")
install(TARGETS _flotilla LIBRARY DESTINATION ${FLOTILLA_PYTHON_INSTALL_DIR})
install(FILES ${FLOTILLA_PYTHON_FILES} DESTINATION ${FLOTILLA_PYTHON_INSTALL_DIR})

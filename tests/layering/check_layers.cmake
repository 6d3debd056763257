# The framework's layers point one way: studies -> io -> engine. Run as
#   cmake -DSOURCE_DIR=<repo> -P tests/layering/check_layers.cmake
# it fails, naming the file and the include, if a file of one layer includes a layer
# above its own, or if a block (blocks/), a model (models/) or a generator includes
# anything of the framework but the engine.
set(allowed_engine "engine")
set(allowed_io "engine|io")
set(allowed_studies "engine|io|studies")
set(violations "")

function(check_directory directory allowed)
  file(GLOB_RECURSE files "${SOURCE_DIR}/${directory}/*.hpp" "${SOURCE_DIR}/${directory}/*.cpp")
  if(NOT files)
    message(FATAL_ERROR "no sources under ${directory}: is SOURCE_DIR (${SOURCE_DIR}) right?")
  endif()
  foreach(file IN LISTS files)
    file(STRINGS "${file}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"framework/")
    foreach(line IN LISTS includes)
      string(REGEX MATCH "\"framework/([a-z_]+)/" match "${line}")
      set(layer "${CMAKE_MATCH_1}")
      if(NOT layer MATCHES "^(${allowed})$")
        file(RELATIVE_PATH relative "${SOURCE_DIR}" "${file}")
        string(STRIP "${line}" line)
        list(APPEND violations "${relative}: ${line} (${directory} may include only ${allowed})")
      endif()
    endforeach()
  endforeach()
  set(violations "${violations}" PARENT_SCOPE)
endfunction()

check_directory(framework/engine "${allowed_engine}")
check_directory(framework/io "${allowed_io}")
check_directory(framework/studies "${allowed_studies}")
check_directory(blocks "${allowed_engine}")
check_directory(generators "${allowed_engine}")
check_directory(models "${allowed_engine}")

list(LENGTH violations count)
if(count GREATER 0)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "${count} include(s) against the layering:\n  ${text}")
endif()
message(STATUS "layering: engine <- io <- studies holds")

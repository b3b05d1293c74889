# Refuses, at configure time, an #include that runs from one layer of the library to a
# layer above it (docs/architecture.md). A layer is a directory include/wheelset/LAYER
# with its sources in src/LAYER; LAYERS lists them from the bottom up. The front ends
# (apps/, python/, ...) may include every layer.
#
# Script mode, for the test that proves the check fails on a back edge:
#   cmake -DROOT=DIR "-DLAYERS=model;integrate;..." -P cmake/LayerCheck.cmake
function(wheelset_check_layers layers root)
  set(violations "")
  list(LENGTH layers n)
  math(EXPR last "${n} - 1")
  foreach(i RANGE ${last})
    list(GET layers ${i} layer)
    file(GLOB_RECURSE files
         "${root}/include/wheelset/${layer}/*.hpp"
         "${root}/src/${layer}/*.cpp" "${root}/src/${layer}/*.hpp")
    foreach(f ${files})
      file(STRINGS "${f}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<]wheelset/")
      foreach(line ${includes})
        string(REGEX REPLACE ".*wheelset/([a-z_]+)/.*" "\\1" target "${line}")
        list(FIND layers "${target}" j)
        if(j EQUAL -1)
          list(APPEND violations "${f}: includes wheelset/${target}/, which is no layer")
        elseif(j GREATER i)
          list(APPEND violations "${f}: layer '${layer}' includes the higher layer '${target}'")
        endif()
      endforeach()
    endforeach()
  endforeach()
  if(violations)
    list(JOIN violations "\n  " text)
    message(FATAL_ERROR "Layer check failed (docs/architecture.md):\n  ${text}")
  endif()
endfunction()

if(CMAKE_SCRIPT_MODE_FILE AND CMAKE_SCRIPT_MODE_FILE STREQUAL CMAKE_CURRENT_LIST_FILE)
  wheelset_check_layers("${LAYERS}" "${ROOT}")
  message(STATUS "Layer check passed: ${ROOT}")
endif()

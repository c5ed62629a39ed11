# Which libraries a stage may link, checked each time the project is
# configured (included by the root CMakeLists.txt once every target exists):
#  - phongd_reference, the oracle for the GL path, decides its pixels from the
#    scene model (api), the shapes' geometry and the frame types alone: no
#    planner, no GL, nothing of what it judges.
#  - phongd_plan runs before any context exists (admission, `phongd plan`,
#    its unit tests): no GL stack.
# A target_link_libraries that breaks one stops the configuration here, with
# the chain of links that brought the offender in. What the sources reach for
# without such a link fails at link time instead: phongd_reference_tests and
# phongd_plan_tests (tests/CMakeLists.txt) link their stage and nothing above it.

# Every target `target` links, directly or through others, as "a<b<c" chains
# from `target` (so a failure can say how an offender came in).
function(phongd_link_chains target out)
  set(seen "")
  set(chains "")
  set(todo "${target}")
  while(todo)
    list(POP_FRONT todo chain)
    string(REGEX REPLACE ".*<" "" current "${chain}")
    if(current IN_LIST seen OR NOT TARGET "${current}")
      continue()
    endif()
    list(APPEND seen "${current}")
    get_target_property(aliased "${current}" ALIASED_TARGET)
    if(aliased)
      set(current "${aliased}")
    endif()
    list(APPEND chains "${chain}")
    set(links "")
    foreach(property LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
      get_target_property(value "${current}" ${property})
      if(value)
        list(APPEND links ${value})
      endif()
    endforeach()
    foreach(link IN LISTS links)
      # A static library's private links appear as $<LINK_ONLY:x>.
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" link "${link}")
      if(NOT link MATCHES "^\\$<")
        list(APPEND todo "${chain}<${link}")
      endif()
    endforeach()
  endwhile()
  set(${out} "${chains}" PARENT_SCOPE)
endfunction()

# Fails unless every phongd library `target` links is one of `allowed`, and it
# links none of the GL stacks.
function(phongd_require_links target)
  cmake_parse_arguments(rule "" "" "ALLOWED" ${ARGN})
  phongd_link_chains(${target} chains)
  set(offending "")
  foreach(chain IN LISTS chains)
    string(REGEX REPLACE ".*<" "" linked "${chain}")
    if(TARGET "${linked}")
      get_target_property(aliased "${linked}" ALIASED_TARGET)
      if(aliased)
        set(linked "${aliased}")
      endif()
    endif()
    if(linked STREQUAL target)
      continue()
    endif()
    if((linked MATCHES "^phongd_" AND NOT linked IN_LIST rule_ALLOWED AND NOT linked STREQUAL "phongd_warnings")
       OR linked MATCHES "^PkgConfig::(EGL|OSMESA|OIIO)$")
      string(REPLACE "<" " -> " chain "${chain}")
      list(APPEND offending "${chain}")
    endif()
  endforeach()
  if(offending)
    list(JOIN offending "\n  " text)
    list(JOIN rule_ALLOWED ", " allowed)
    message(FATAL_ERROR "${target} may link only ${allowed} (cmake/LinkRules.cmake), but links:\n  ${text}")
  endif()
endfunction()

phongd_require_links(phongd_reference ALLOWED phongd_api phongd_geometry phongd_frame)
phongd_require_links(phongd_plan ALLOWED phongd_api phongd_geometry phongd_frame)

# bedload_add_plugin(NAME SOURCES src... ENTRY entry.cpp [OUTPUT_DIRECTORY dir])
#
# Builds a plugin in two forms:
#  - <NAME>_objects: an object library with the types and their registration
#    function, for unit tests that register them without dlopen;
#  - bedload_<NAME>: the loadable module libbedload_<NAME>.so (the objects plus
#    ENTRY, the file with BEDLOAD_PLUGIN(...)), which a workflow loads by
#    listing NAME under `plugins:`.
function(bedload_add_plugin name)
  cmake_parse_arguments(ARG "" "ENTRY;OUTPUT_DIRECTORY" "SOURCES" ${ARGN})
  if(NOT ARG_ENTRY)
    message(FATAL_ERROR "bedload_add_plugin(${name}): ENTRY (the file with BEDLOAD_PLUGIN) is required")
  endif()
  add_library(${name}_objects OBJECT ${ARG_SOURCES})
  target_link_libraries(${name}_objects PUBLIC bedload::framework)
  set_target_properties(${name}_objects PROPERTIES POSITION_INDEPENDENT_CODE ON
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  add_library(bedload_${name} MODULE ${ARG_ENTRY})
  target_link_libraries(bedload_${name} PRIVATE ${name}_objects bedload::framework)
  if(NOT BEDLOAD_FUZZ)  # the sanitizer runtime is the fuzz executable's
    target_link_options(bedload_${name} PRIVATE -Wl,--no-undefined)  # a missing symbol fails the build, not the run
  endif()
  set_target_properties(bedload_${name} PROPERTIES PREFIX "lib" OUTPUT_NAME "bedload_${name}"
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  if(ARG_OUTPUT_DIRECTORY)
    set_target_properties(bedload_${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY})
  elseif(BEDLOAD_PLUGIN_OUTPUT_DIRECTORY)
    set_target_properties(bedload_${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${BEDLOAD_PLUGIN_OUTPUT_DIRECTORY})
  endif()
  if(COMMAND bedload_set_warnings)
    bedload_set_warnings(${name}_objects)
    bedload_set_warnings(bedload_${name})
  endif()
endfunction()

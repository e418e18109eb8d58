# dist_stage.cmake -- cmake -DZIP= -DOUT= -DSTAGE= -DEXE= -DDATA= -DTEXT= -P
# Lays out the release under STAGE/RAYCASTR and zips that folder into OUT,
# so that unzipping makes one RAYCASTR\ to cd into.  Names become upper
# case and must fit 8.3, as DOS needs them; text files get CR LF.
function(dos_name in out)
  string(TOUPPER ${in} up)
  set(base "")
  set(ext "")
  if(up MATCHES "^([A-Z0-9_-]+)(\\.([A-Z0-9_-]+))?$")
    string(LENGTH "${CMAKE_MATCH_1}" base)
    string(LENGTH "${CMAKE_MATCH_3}" ext)
  endif()
  if(base EQUAL 0 OR base GREATER 8 OR ext GREATER 3)
    message(FATAL_ERROR "${in} is not an 8.3 DOS name")
  endif()
  set(${out} ${up} PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${STAGE})
file(REMOVE ${OUT})                     # zip would add to an old archive
set(TOP ${STAGE}/RAYCASTR)              # the archive's one top folder
file(MAKE_DIRECTORY ${TOP}/DATA)
file(COPY_FILE ${EXE} ${TOP}/RAYCASTR.EXE)

file(GLOB entries RELATIVE ${DATA} ${DATA}/*)
foreach(name IN LISTS entries)
  if(name MATCHES "^\\.")
    continue()                          # .keep and the like belong to the tree only
  endif()
  if(IS_DIRECTORY ${DATA}/${name})
    message(FATAL_ERROR "data/${name}: the release has no subdirectories under DATA")
  endif()
  dos_name(${name} dos)
  if(EXISTS ${TOP}/DATA/${dos})
    message(FATAL_ERROR "data/${name}: two files are ${dos} in DOS")
  endif()
  file(COPY_FILE ${DATA}/${name} ${TOP}/DATA/${dos})
endforeach()

foreach(text IN LISTS TEXT)
  get_filename_component(name ${text} NAME)
  dos_name(${name} dos)
  if(NOT name STREQUAL dos)
    message(FATAL_ERROR "dist/${name}: the release's files are named as DOS shows them (${dos})")
  endif()
  file(READ ${text} body)
  string(REPLACE "\r\n" "\n" body "${body}")
  string(REPLACE "\n" "\r\n" body "${body}")
  file(WRITE ${TOP}/${name} "${body}")
endforeach()

# -D: no directory entries, only files (each under RAYCASTR/); -X: no host
# attributes.
execute_process(COMMAND ${ZIP} -q -X -D -r ${OUT} RAYCASTR WORKING_DIRECTORY ${STAGE}
    RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "zip failed (${rc})")
endif()

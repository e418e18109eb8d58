# web_stage.cmake -- cmake -DOUT= -DSRC= -DEXE= -DEMULATORS= -P
# Lays out the web page under OUT:
#   index.html, raycastr-web.js  the page and its front end (tools/web)
#   serve.js                     the tiny static server (node serve.js)
#   README.TXT                   the release's README (dist/README.TXT)
#   emulators/                   DOSBox-X: emulators.js, wdosbox-x.js/.wasm, LICENSE
#   dos/DRIVE.ZIP                drive C: RAYCASTR.EXE and DATA\, zipped
#   dos/DOSBOX.CONF              dosbox.conf as it is
#   dos/DATA/*.SCN               the scenes again, for the page's chooser
#   files.json                   the program's name and the scenes (DEMO.SCN first)
# The page fetches dos/DRIVE.ZIP and dos/DOSBOX.CONF by these names, before
# files.json is in.
if(NOT EXISTS ${EMULATORS}/dist/wdosbox-x.wasm)
  message(FATAL_ERROR "${EMULATORS} is missing: run `npm ci` in tools/harness (tools/dev.sh does)")
endif()
file(READ ${EMULATORS}/package.json pkg)
string(JSON version GET "${pkg}" version)
if(NOT version STREQUAL "8.4.2")
  message(FATAL_ERROR "emulators ${version} in node_modules; the page is written for 8.4.2")
endif()

file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT}/emulators ${OUT}/dos/DATA)
foreach(f index.html raycastr-web.js serve.js)
  file(COPY_FILE ${SRC}/tools/web/${f} ${OUT}/${f})
endforeach()
file(COPY_FILE ${SRC}/dist/README.TXT ${OUT}/README.TXT)
foreach(f dist/emulators.js dist/wdosbox-x.js dist/wdosbox-x.wasm LICENSE)
  get_filename_component(name ${f} NAME)
  file(COPY_FILE ${EMULATORS}/${f} ${OUT}/emulators/${name})
endforeach()

# The drive: RAYCASTR.EXE and DATA\ in one zip (one fetch; the emulator
# unpacks it into the folder dosbox.conf mounts), staged under drive/.
set(drive ${OUT}/drive)
file(MAKE_DIRECTORY ${drive}/DATA)
file(COPY_FILE ${EXE} ${drive}/RAYCASTR.EXE)
file(COPY_FILE ${SRC}/dosbox.conf ${OUT}/dos/DOSBOX.CONF)
set(members RAYCASTR.EXE)
set(scenes "")
file(GLOB entries RELATIVE ${SRC}/data ${SRC}/data/*)
list(SORT entries)
foreach(name IN LISTS entries)
  if(name MATCHES "^\\." OR IS_DIRECTORY ${SRC}/data/${name})
    continue()
  endif()
  file(COPY_FILE ${SRC}/data/${name} ${drive}/DATA/${name})
  list(APPEND members DATA/${name})
  if(name MATCHES "\\.[Ss][Cc][Nn]$")
    file(COPY_FILE ${SRC}/data/${name} ${OUT}/dos/DATA/${name})
    list(APPEND scenes "\"${name}\"")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E tar cf ${OUT}/dos/DRIVE.ZIP --format=zip --mtime=2000-01-01 -- ${members}
  WORKING_DIRECTORY ${drive} RESULT_VARIABLE zipped)
if(NOT zipped EQUAL 0)
  message(FATAL_ERROR "cmake -E tar could not write ${OUT}/dos/DRIVE.ZIP")
endif()
file(REMOVE_RECURSE ${drive})
# DEMO.SCN, the program's own default, first: the page starts with it.
list(FIND scenes "\"DEMO.SCN\"" demo)
if(demo GREATER -1)
  list(REMOVE_AT scenes ${demo})
  list(PREPEND scenes "\"DEMO.SCN\"")
endif()
list(JOIN scenes ", " scenes)
file(WRITE ${OUT}/files.json "{\n  \"exe\": \"RAYCASTR.EXE\",\n  \"scenes\": [${scenes}]\n}\n")

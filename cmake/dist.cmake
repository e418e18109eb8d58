# dist.cmake -- the `dist` target: build/RAYCASTR.ZIP as the shareware
# release shipped it: one folder RAYCASTR\ holding RAYCASTR.EXE, DATA\ (every
# file of data/), DOSBOX.CFG and README.TXT, the text files with DOS line
# ends.  dist_stage.cmake does the work at build time so the archive always
# matches the current files.
find_program(ZIP_EXECUTABLE zip)
set(DIST_ZIP ${CMAKE_BINARY_DIR}/RAYCASTR.ZIP)
if(ZIP_EXECUTABLE)
  file(GLOB DIST_DATA CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/data/*)
  set(DIST_TEXT ${CMAKE_SOURCE_DIR}/dist/README.TXT ${CMAKE_SOURCE_DIR}/dist/DOSBOX.CFG)
  add_custom_command(OUTPUT ${DIST_ZIP}
    COMMAND ${CMAKE_COMMAND} -DZIP=${ZIP_EXECUTABLE} -DOUT=${DIST_ZIP}
            -DSTAGE=${CMAKE_BINARY_DIR}/dist -DEXE=${CMAKE_BINARY_DIR}/RAYCASTR.EXE
            -DDATA=${CMAKE_SOURCE_DIR}/data "-DTEXT=${DIST_TEXT}"
            -P ${CMAKE_SOURCE_DIR}/cmake/dist_stage.cmake
    DEPENDS ${CMAKE_BINARY_DIR}/RAYCASTR.EXE RAYCASTR.EXE_exe ${DIST_DATA} ${DIST_TEXT}
            ${CMAKE_SOURCE_DIR}/cmake/dist_stage.cmake
    COMMENT "zip -> RAYCASTR.ZIP" VERBATIM)
  add_custom_target(dist DEPENDS ${DIST_ZIP})
else()
  message(STATUS "zip not found: no dist target")
endif()

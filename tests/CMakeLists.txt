find_package(GTest REQUIRED)
add_executable(unit_tests unit/test_rtlib.cpp unit/test_text.cpp unit/test_scene.cpp)
target_link_libraries(unit_tests rc_core GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE RC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(unit_tests)

# PCX codec and the committed data/ files (read from the source tree).
add_executable(pcx_tests unit/test_pcx.cpp)
target_link_libraries(pcx_tests rc_core GTest::gtest_main)
target_compile_definitions(pcx_tests PRIVATE RC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(pcx_tests)

# The engine core: tables, casts against an exact reference, drawing, movement.
add_executable(engine_tests unit/test_tables.cpp unit/test_cast.cpp unit/test_move.cpp unit/test_replay.cpp)
target_link_libraries(engine_tests rc_core GTest::gtest_main)
target_include_directories(engine_tests PRIVATE ${CMAKE_SOURCE_DIR}/tools/accuracy)
target_compile_definitions(engine_tests PRIVATE RC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(engine_tests)

# The precision variants (/P:) on the hard cases, and again built with
# UBSan (every core source, -fsanitize=undefined, no recovery).
add_executable(variant_tests unit/test_variants.cpp)
target_link_libraries(variant_tests rc_core GTest::gtest_main)
target_include_directories(variant_tests PRIVATE ${CMAKE_SOURCE_DIR}/tools/accuracy)
gtest_discover_tests(variant_tests)
# The exhaustive hard-case suite on the shipped scenes (docs/accuracy.md).
add_executable(scene_tests unit/test_scenes.cpp)
target_link_libraries(scene_tests rc_core GTest::gtest_main)
target_include_directories(scene_tests PRIVATE ${CMAKE_SOURCE_DIR}/tools/accuracy)
target_compile_definitions(scene_tests PRIVATE RC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(scene_tests)
set(UBSAN_SOURCES ${CORE_SOURCES} ${FLOAT_SOURCES} src/host/platform.cpp)
list(TRANSFORM UBSAN_SOURCES PREPEND ${CMAKE_SOURCE_DIR}/)
add_executable(variant_tests_ubsan unit/test_variants.cpp ${UBSAN_SOURCES})
target_include_directories(variant_tests_ubsan PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/tools/accuracy)
target_compile_options(variant_tests_ubsan PRIVATE -fsanitize=undefined -fno-sanitize-recover=all)
target_link_options(variant_tests_ubsan PRIVATE -fsanitize=undefined)
target_link_libraries(variant_tests_ubsan GTest::gtest_main)
add_test(NAME variant_tests_ubsan COMMAND variant_tests_ubsan)
# raycastr-host with ASan (and its LeakSanitizer) and UBSan, no recovery:
# host_cli.sh again with it (frames with the face, /RESERVE to the end and
# through an error exit, every refusal); any report fails the case.
add_executable(raycastr-host-san ${CMAKE_SOURCE_DIR}/src/host/main.cpp ${UBSAN_SOURCES})
target_include_directories(raycastr-host-san PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_compile_options(raycastr-host-san PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all)
target_link_options(raycastr-host-san PRIVATE -fsanitize=address,undefined)

# /SELFTEST's comparison code catches deliberately wrong routines.
add_executable(selftest_tests unit/test_selftest.cpp)
target_link_libraries(selftest_tests rc_core GTest::gtest_main)
target_compile_definitions(selftest_tests PRIVATE RC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(selftest_tests)

# The committed data/*.PCX must be exactly what tools/mkdata generates.
add_test(NAME mkdata_reproduces_data
    COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:mkdata> -DOUT=${CMAKE_BINARY_DIR}/mkdata_check
            -DDATA=${CMAKE_SOURCE_DIR}/data -DFILES=*.PCX -P ${CMAKE_SOURCE_DIR}/tools/checks/reproduces.cmake)

# The committed data/*.SCN must be exactly what tools/mkscenes.py generates.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME mkscenes_reproduces_data
      COMMAND ${CMAKE_COMMAND} "-DGENERATOR=${Python3_EXECUTABLE};${CMAKE_SOURCE_DIR}/tools/mkscenes.py"
              -DOUT=${CMAKE_BINARY_DIR}/mkscenes_check -DDATA=${CMAKE_SOURCE_DIR}/data -DFILES=*.SCN
              -P ${CMAKE_SOURCE_DIR}/tools/checks/reproduces.cmake)
else()
  message(STATUS "python3 not found: mkscenes_reproduces_data not registered")
endif()

# asm/*.asm in TASM style (docs/asm.md): no NASM-only form outside the
# prelude asm/tasm.inc; the selftest plants each banned form and must see
# every one caught.
add_test(NAME asm_style COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/asm_style.sh)
add_test(NAME asm_style_selftest COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/asm_style.sh --selftest)
# The layers of docs/design.md: no include upward, sideways or in a cycle.
add_test(NAME layers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layers.sh)
add_test(NAME layers_selftest COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layers.sh --selftest)
# Every path the docs and the sources name exists in the tree; the selftest
# plants stale ones in a scratch doc and must see each caught.
add_test(NAME docs_paths COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs_paths.sh)
add_test(NAME docs_paths_selftest COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs_paths.sh --selftest)

# ---- fuzzing (tests/fuzz): libFuzzer targets for the scene parser and the PCX
# decoder, built by clang++ from the same core sources with ASan and UBSan.
find_program(FUZZ_CXX NAMES clang++-14 clang++)
if(FUZZ_CXX)
  set(FUZZ_SOURCES base/text.cpp base/reader.cpp base/scene.cpp base/pcx.cpp host/platform.cpp)
  list(TRANSFORM FUZZ_SOURCES PREPEND ${CMAKE_SOURCE_DIR}/src/)
  foreach(t scene pcx)
    set(src ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_${t}.cpp)
    add_custom_command(OUTPUT fuzz_${t}
        COMMAND ${FUZZ_CXX} -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                -I${CMAKE_SOURCE_DIR}/src -I${CMAKE_CURRENT_SOURCE_DIR}/fuzz ${src} ${FUZZ_SOURCES} -o fuzz_${t}
        DEPENDS ${src} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/input_file.h ${FUZZ_SOURCES}
        IMPLICIT_DEPENDS CXX ${src})
    add_custom_target(fuzz_${t}_build ALL DEPENDS fuzz_${t})
    # Seeds, regressions and data/ are replayed first, then 200000 executions.
    add_test(NAME fuzz_${t} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run.sh
        ${CMAKE_CURRENT_BINARY_DIR}/fuzz_${t} 200000 ${CMAKE_CURRENT_BINARY_DIR}/fuzz_${t}_work
        ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds/${t} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regress/${t}
        ${CMAKE_SOURCE_DIR}/data)
    set_tests_properties(fuzz_${t} PROPERTIES TIMEOUT 360 LABELS fuzz)
  endforeach()
else()
  message(STATUS "clang++ not found: fuzz tests (tests/fuzz) not registered")
endif()

# ---- emulator tests: tests/emu/*.js through the Node harness (tools/harness,
# `npm ci` there first) against the DOS build and its staged data/.
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE)
  set(EMU_EXE ${CMAKE_BINARY_DIR}/RAYCASTR.EXE)
  set(EMU_DATA ${CMAKE_BINARY_DIR}/data)
  # Every tests/emu/*.js on node:test is a test, emu_NAME; its own line
  #   // ctest: timeout SECONDS [args NAME...] [skip77]
  # gives its timeout, its arguments (default EXE DATA, names below) and
  # whether exit 77 means skipped (a tool missing).  Those built by a
  # fixture are registered by hand further down.
  set(EMU_BY_HAND dist web)
  set(EMU_ARG_EXE ${EMU_EXE})
  set(EMU_ARG_DATA ${EMU_DATA})
  set(EMU_ARG_HOST $<TARGET_FILE:raycastr-host>)
  set(EMU_ARG_ACCURACY $<TARGET_FILE:accuracy>)
  set(EMU_ARG_MAP ${CMAKE_BINARY_DIR}/dos/RAYCASTR.EXE.map)
  set(EMU_ARG_RC320160 ${CMAKE_BINARY_DIR}/RC320160.EXE)
  set(EMU_ARG_SCREEN_DIFF ${CMAKE_BINARY_DIR}/screen-diff)
  file(GLOB emu_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/emu/*.js)
  foreach(file IN LISTS emu_tests)
    get_filename_component(name ${file} NAME_WE)
    file(READ ${file} body)
    if(NOT body MATCHES "require\\(\"node:test\"\\)" OR name IN_LIST EMU_BY_HAND)
      continue()                        # a helper (common.js ...) or a fixture's test
    endif()
    if(NOT body MATCHES "\n// ctest: timeout ([0-9]+)( args [A-Z0-9_ ]+)?( skip77)?\n")
      message(FATAL_ERROR "tests/emu/${name}.js: no `// ctest: timeout SECONDS [args ...] [skip77]` line")
    endif()
    set(timeout ${CMAKE_MATCH_1})
    set(skip "${CMAKE_MATCH_3}")
    set(names EXE DATA)
    if(CMAKE_MATCH_2)
      string(REPLACE " args " "" names "${CMAKE_MATCH_2}")
      separate_arguments(names UNIX_COMMAND "${names}")
    endif()
    set(args)
    foreach(a IN LISTS names)
      if(NOT DEFINED EMU_ARG_${a})
        message(FATAL_ERROR "tests/emu/${name}.js: no test argument ${a}")
      endif()
      list(APPEND args ${EMU_ARG_${a}})
    endforeach()
    add_test(NAME emu_${name} COMMAND ${NODE_EXECUTABLE} ${file} ${args})
    set_tests_properties(emu_${name} PROPERTIES TIMEOUT ${timeout} LABELS emu)
    if(skip)
      set_tests_properties(emu_${name} PROPERTIES SKIP_RETURN_CODE 77)
    endif()
  endforeach()
  # The real-hardware cycle model (tools/cyclemodel): its cost table and trace
  # parser on hand-written lines and a committed fixture (no emulator), and its
  # dosbox-debug tracer on one real frame (exit 77 = dosbox-debug or tmux missing).
  foreach(t costs parser walk)
    add_test(NAME cyclemodel_${t} COMMAND ${NODE_EXECUTABLE} --test ${CMAKE_CURRENT_SOURCE_DIR}/cyclemodel/test_${t}.js)
    set_tests_properties(cyclemodel_${t} PROPERTIES TIMEOUT 30)
  endforeach()
  add_test(NAME emu_cyclemodel_trace COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cyclemodel/tracer.js
      ${EMU_EXE} ${EMU_DATA} ${CMAKE_BINARY_DIR}/dos/RAYCASTR.EXE.map)
  set_tests_properties(emu_cyclemodel_trace PROPERTIES TIMEOUT 180 LABELS emu SKIP_RETURN_CODE 77)
  # Every tool under tools/ answers --help, -h and an unknown option
  # (tests/tools/help.js finds them); the long ones end their emulators and
  # tmux servers on SIGINT/SIGTERM (exit 77 = dosbox-debug, tmux or dosbox missing).
  add_test(NAME tools_help COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/help.js)
  set_tests_properties(tools_help PROPERTIES TIMEOUT 600)
  # The command blocks the docs mark <!-- runnable --> (tests/docs/runnable.js).
  add_test(NAME docs_runnable COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/runnable.js ${CMAKE_BINARY_DIR})
  set_tests_properties(docs_runnable PROPERTIES TIMEOUT 300)
  add_test(NAME emu_tools_interrupt COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/interrupt.js ${CMAKE_BINARY_DIR})
  set_tests_properties(emu_tools_interrupt PROPERTIES TIMEOUT 900 LABELS emu SKIP_RETURN_CODE 77)
  # The release archive (cmake/dist.cmake), built first by the dist_zip fixture.
  if(TARGET dist)
    add_test(NAME dist_zip COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target dist)
    add_test(NAME emu_dist COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/emu/dist.js
        ${CMAKE_BINARY_DIR}/RAYCASTR.ZIP ${CMAKE_SOURCE_DIR}/data $<TARGET_FILE:raycastr-host>)
    # dist builds web/ too: never at the same time as web_page (RESOURCE_LOCK)
    set_tests_properties(dist_zip PROPERTIES FIXTURES_SETUP dist TIMEOUT 120 RESOURCE_LOCK build_tree)
    set_tests_properties(emu_dist PROPERTIES FIXTURES_REQUIRED dist TIMEOUT 180 LABELS emu)
  endif()
  # The web page (cmake/web.cmake) in headless Chromium, built first by the
  # web_page fixture; exit 77 = Chromium cannot start.
  if(TARGET web)
    add_test(NAME web_page COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target web)
    add_test(NAME emu_web COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/emu/web.js
        ${CMAKE_BINARY_DIR}/web ${CMAKE_BINARY_DIR}/web-test)
    set_tests_properties(web_page PROPERTIES FIXTURES_SETUP web TIMEOUT 120 RESOURCE_LOCK build_tree)
    set_tests_properties(emu_web PROPERTIES FIXTURES_REQUIRED web TIMEOUT 240 LABELS emu SKIP_RETURN_CODE 77)
  endif()
  # Golden frames (tests/golden): RAYCASTR.EXE in both emulators must equal
  # the committed raycastr-host renders byte for byte.  The host's own
  # comparison is a change detector, not a proof of correctness: the goldens
  # are raycastr-host renders (golden.js update), so it fails on any change to
  # the frames, right or wrong; the casts' correctness is tested against the
  # exact reference (tests/unit/test_cast.cpp, test_variants.cpp).
  set(GOLDEN ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/harness/bin/golden.js)
  set(GOLDEN_ARGS --host $<TARGET_FILE:raycastr-host> --exe ${EMU_EXE} --data ${EMU_DATA}
      --out ${CMAKE_BINARY_DIR}/golden-diff)
  add_test(NAME golden_host_change_detector COMMAND ${GOLDEN} host ${GOLDEN_ARGS})
  add_test(NAME emu_golden_dosboxx COMMAND ${GOLDEN} dos ${GOLDEN_ARGS})
  add_test(NAME emu_golden_dosbox074 COMMAND ${GOLDEN} dos --emulator dosbox074 ${GOLDEN_ARGS})
  set_tests_properties(golden_host_change_detector PROPERTIES TIMEOUT 30)
  # The recorded demo (tests/golden/play): the same dumped frames on every run,
  # in both emulators and with /C, equal to the host's and to its /SHOTs.
  set(PLAYBACK ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/harness/bin/playback.js)
  set(PLAYBACK_ARGS --host $<TARGET_FILE:raycastr-host> --exe ${EMU_EXE} --data ${EMU_DATA}
      --out ${CMAKE_BINARY_DIR}/playback-diff)
  add_test(NAME playback_host COMMAND ${PLAYBACK} host ${PLAYBACK_ARGS})
  add_test(NAME emu_playback_dosboxx COMMAND ${PLAYBACK} dos ${PLAYBACK_ARGS})
  add_test(NAME emu_playback_dosboxx_cpp COMMAND ${PLAYBACK} dos --extra /C ${PLAYBACK_ARGS})
  add_test(NAME emu_playback_dosbox074 COMMAND ${PLAYBACK} dos --emulator dosbox074 ${PLAYBACK_ARGS})
  set_tests_properties(playback_host PROPERTIES TIMEOUT 30)
  set_tests_properties(emu_playback_dosboxx emu_playback_dosboxx_cpp emu_playback_dosbox074
      PROPERTIES TIMEOUT 120 LABELS emu)
  set_tests_properties(emu_golden_dosboxx emu_golden_dosbox074 PROPERTIES TIMEOUT 180 LABELS emu)
else()
  message(STATUS "node not found: emulator tests (tests/emu) not registered")
endif()

# ---- style (HACKING.md): C++ as .clang-format lays it out ----------------
add_test(NAME format COMMAND ${CMAKE_SOURCE_DIR}/tools/checks/format.sh)

# raycastr-host's write failures (/dev/full, a file-size limit), directories,
# device names and bad values: errorlevels, messages, the old file kept.
add_test(NAME host_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/host_cli.sh $<TARGET_FILE:raycastr-host> ${CMAKE_SOURCE_DIR}/data)
add_test(NAME host_cli_sanitized COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/host_cli.sh $<TARGET_FILE:raycastr-host-san> ${CMAKE_SOURCE_DIR}/data)
set_tests_properties(host_cli_sanitized PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0;UBSAN_OPTIONS=print_stacktrace=1")

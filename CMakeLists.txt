cmake_minimum_required(VERSION 3.20)
project(RAYCASTR LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# The portable core: the same files build RAYCASTR.EXE and the host library.
set(CORE_SOURCES
    src/base/text.cpp
    src/base/reader.cpp
    src/base/rtlib.cpp
    src/base/scene.cpp
    src/base/pcx.cpp
    src/render/map.cpp
    src/render/tables.cpp
    src/render/cast.cpp
    src/render/draw.cpp
    src/render/effects.cpp
    src/render/present.cpp
    src/render/overhead.cpp
    src/engine/routines.cpp
    src/engine/selftest.cpp
    src/game/move.cpp
    src/game/options.cpp
    src/game/replay.cpp
    src/engine/engine.cpp
    src/engine/load.cpp
    src/game/game.cpp
    src/game/report.cpp
    src/variants/variants.cpp
    src/variants/fine.cpp
    src/variants/dda.cpp)
# Compiled for the 387 in RAYCASTR.EXE (cmake/dos.cmake FLOAT): /P:float.
set(FLOAT_SOURCES src/variants/float.cpp)

# ---- host ------------------------------------------------------------------
add_library(rc_core STATIC ${CORE_SOURCES} ${FLOAT_SOURCES} src/host/platform.cpp)
target_include_directories(rc_core PUBLIC src)
target_compile_options(rc_core PRIVATE -Wall -Wextra)
add_executable(raycastr-host src/host/main.cpp)
target_link_libraries(raycastr-host rc_core)
add_subdirectory(tools/mkdata)
add_subdirectory(tools/stages)
add_subdirectory(tools/accuracy)

# ---- DOS -------------------------------------------------------------------
include(cmake/dos.cmake)
# Run once or between frames, built for size (cmake/dos.cmake COLD).  Not
# src/base/scene.cpp: at -Os DEMO.SCN parses 30 ms sooner, a start-up's
# worth for 336 bytes (docs/performance.md, Start-up).
set(DOS_COLD src/base/text.cpp src/base/reader.cpp src/game/options.cpp src/game/report.cpp
    src/engine/selftest.cpp src/dos/main.cpp src/dos/platform.cpp src/game/game.cpp src/game/replay.cpp
    src/render/effects.cpp src/engine/load.cpp src/dos/fault.cpp src/game/move.cpp)
set(DOS_HOT ${CORE_SOURCES} src/dos/routines.cpp src/dos/scale.cpp)
list(REMOVE_ITEM DOS_HOT ${DOS_COLD})
set(RAYCASTR_DOS
    SOURCES ${DOS_HOT}
    COLD ${DOS_COLD}
    NOBUILTIN src/dos/rt.cpp
    FLOAT ${FLOAT_SOURCES}
    ASM asm/start.asm asm/keyboard.asm asm/timer.asm asm/cast.asm asm/dda.asm asm/fine.asm asm/float.asm asm/draw.asm
        asm/present.asm asm/overhead.asm)
dos_executable(NAME RAYCASTR.EXE ${RAYCASTR_DOS})
# Benchmark-only builds with another view size (docs/performance.md): the
# same program, one table step per column, the view centred on the screen.
foreach(view 160x80 320x160)
  string(REPLACE "x" ";" wh ${view})
  list(GET wh 0 w)
  list(GET wh 1 h)
  string(REPLACE "x" "" name ${view})
  string(SUBSTRING "RC${name}" 0 8 name)
  dos_executable(NAME ${name}.EXE ${RAYCASTR_DOS} DEFINES RC_VIEW_W=${w} RC_VIEW_H=${h})
endforeach()
# RCNOFX.EXE (not shipped): the program without the effects code (effects.h:
# RC_NO_EFFECTS), what docs/effects.md measures the plain set against.
option(RC_NOFX "also build RCNOFX.EXE, RAYCASTR without the effects code" OFF)
if(RC_NOFX)
  dos_executable(NAME RCNOFX.EXE ${RAYCASTR_DOS} DEFINES RC_NO_EFFECTS=1)
endif()
# BLITTEST.EXE, as the seed shipped: block-move rates into system and video
# memory (docs/performance.md).
dos_executable(NAME BLITTEST.EXE
    SOURCES tools/blittest/blittest.cpp src/dos/platform.cpp src/dos/fault.cpp src/base/text.cpp src/base/rtlib.cpp
    NOBUILTIN src/dos/rt.cpp
    ASM asm/start.asm asm/keyboard.asm asm/timer.asm asm/blittest.asm)
include(cmake/dist.cmake)              # `dist`: build/RAYCASTR.ZIP
include(cmake/web.cmake)               # `web`: build/web/, the page; `dist` adds RAYCASTR-WEB.ZIP

# ---- tests -----------------------------------------------------------------
enable_testing()
add_subdirectory(tests)
# float.cpp must round each operation once, as IEEE double (its header): no
# FMA contraction in any host target that compiles it (DOS: cmake/dos.cmake).
set_source_files_properties(${FLOAT_SOURCES} DIRECTORY ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tests
                            PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

# The build tree is what DOSBox mounts as C: RAYCASTR.EXE plus data/.
add_custom_target(stage_data ALL
    COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_SOURCE_DIR}/data ${CMAKE_BINARY_DIR}/data)

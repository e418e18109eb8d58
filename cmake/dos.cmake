# dos.cmake -- builds RAYCASTR.EXE: clang++ -m16 for every C++ file, nasm -t
# for every .asm file (TASM style, asm/tasm.inc), GNU ld with src/dos/raycastr.ld, objcopy to MZ.
find_program(DOS_CXX clang++ REQUIRED)
find_program(NASM nasm REQUIRED)
find_program(GNU_LD ld REQUIRED)
find_program(OBJCOPY objcopy REQUIRED)

set(DOS_CXXFLAGS
    -m16 -march=i386 -mno-80387 -ffreestanding -fno-pic -fno-pie
    -fno-stack-protector -fcf-protection=none -fno-asynchronous-unwind-tables
    -fno-unwind-tables -fno-common -fno-delete-null-pointer-checks
    -ffunction-sections -fdata-sections -nostdlib -nostdinc -mstack-alignment=4
    -Os -std=c++17 -fno-exceptions -fno-rtti -fno-threadsafe-statics
    -Wall -Wextra -Werror -DRC_DOS=1 -I${CMAKE_SOURCE_DIR}/src)

set(DOS_OBJ_DIR ${CMAKE_BINARY_DIR}/dos)
file(MAKE_DIRECTORY ${DOS_OBJ_DIR})

# FLOAT files are compiled for the 387 (without -mno-80387); they must not
# call a maths library (the link has none) nor pass doubles to other files,
# and round each operation once (-ffp-contract=off, src/variants/float.cpp).
set(DOS_FLOAT_CXXFLAGS ${DOS_CXXFLAGS} -ffp-contract=off)
list(REMOVE_ITEM DOS_FLOAT_CXXFLAGS -mno-80387)

# COLD files run once or between frames (parsing, the report, /SELFTEST, DOS
# services, the frame loop's bookkeeping around the stages): -Oz, the
# smallest code, so that the one 64 KB code segment keeps room for the asm
# and the Memory line stays high; no stage of a frame is among them.
set(DOS_COLD_CXXFLAGS ${DOS_CXXFLAGS})
list(TRANSFORM DOS_COLD_CXXFLAGS REPLACE "^-Os$" "-Oz")

# dos_executable(NAME <exe> SOURCES <cpp...> ASM <asm...> [NOBUILTIN <cpp...>] [FLOAT <cpp...>]
#                [COLD <cpp...>] [DEFINES NAME=VALUE...])   DEFINES reach clang++, nasm and the layout
function(dos_executable)
  cmake_parse_arguments(D "" "NAME" "SOURCES;ASM;NOBUILTIN;FLOAT;COLD;DEFINES" ${ARGN})
  list(TRANSFORM D_DEFINES PREPEND -D OUTPUT_VARIABLE defs)
  set(objdir ${DOS_OBJ_DIR}/${D_NAME}.obj)
  file(MAKE_DIRECTORY ${objdir})                             # objects per EXE
  # layout.inc: the constants and structure offsets the asm shares with the
  # C++ (docs/asm.md), printed by tools/layout built for the host with this
  # EXE's DEFINES; nasm finds it through -I${objdir}/.
  set(layout_gen ${D_NAME}_layout)
  add_executable(${layout_gen} ${CMAKE_SOURCE_DIR}/tools/layout/layout.cpp)
  target_include_directories(${layout_gen} PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_compile_definitions(${layout_gen} PRIVATE ${D_DEFINES})
  target_compile_options(${layout_gen} PRIVATE -Wall -Wextra -Werror)
  set_target_properties(${layout_gen} PROPERTIES OUTPUT_NAME layout RUNTIME_OUTPUT_DIRECTORY ${objdir})
  # layout_check.h: the same numbers as static_asserts, which the DOS
  # compile of src/dos/routines.cpp checks against clang -m16's layout.
  # layout.json: the screen geometry for the Node tests and tools
  # (tools/harness/lib/layout.js).
  set(layout ${objdir}/layout.inc)
  set(layout_check ${objdir}/layout_check.h)
  add_custom_command(OUTPUT ${layout} ${layout_check} ${objdir}/layout.json
    COMMAND ${layout_gen} ${layout} ${layout_check} ${objdir}/layout.json
    DEPENDS ${layout_gen}
    COMMENT "tools/layout -> ${D_NAME}.obj/layout.inc" VERBATIM)
  set(objs)
  foreach(src IN LISTS D_SOURCES D_NOBUILTIN D_FLOAT D_COLD)
    file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/${src})
    string(REPLACE "/" "_" tag ${rel})
    set(obj ${DOS_OBJ_DIR}/${D_NAME}.obj/${tag}.o)
    set(extra)
    set(flags ${DOS_CXXFLAGS})
    if(src IN_LIST D_NOBUILTIN)
      set(extra -fno-builtin)
    endif()
    if(src IN_LIST D_FLOAT)
      set(flags ${DOS_FLOAT_CXXFLAGS})
    elseif(src IN_LIST D_COLD)
      set(flags ${DOS_COLD_CXXFLAGS})
    endif()
    set(deps)
    if(src STREQUAL "src/dos/routines.cpp")
      set(deps ${layout_check})
    endif()
    add_custom_command(OUTPUT ${obj}
      COMMAND ${DOS_CXX} ${flags} ${extra} ${defs} -I${objdir} -MD -MF ${obj}.d
              -c ${CMAKE_SOURCE_DIR}/${src} -o ${obj}
      DEPENDS ${CMAKE_SOURCE_DIR}/${src} ${deps}
      DEPFILE ${obj}.d
      COMMENT "clang++ -m16 ${rel}" VERBATIM)
    list(APPEND objs ${obj})
  endforeach()
  foreach(src IN LISTS D_ASM)
    get_filename_component(base ${src} NAME_WE)
    set(obj ${DOS_OBJ_DIR}/${D_NAME}.obj/asm_${base}.o)
    add_custom_command(OUTPUT ${obj}
      COMMAND ${NASM} -t -f elf32 -w+all -Werror ${defs} -I${CMAKE_SOURCE_DIR}/asm/ -I${objdir}/
              -MD ${obj}.d ${CMAKE_SOURCE_DIR}/${src} -o ${obj}
      DEPENDS ${CMAKE_SOURCE_DIR}/${src} ${CMAKE_SOURCE_DIR}/asm/tasm.inc ${layout}
      DEPFILE ${obj}.d
      COMMENT "nasm -t ${src}" VERBATIM)
    list(APPEND objs ${obj})
  endforeach()
  set(exe ${CMAKE_BINARY_DIR}/${D_NAME})
  set(elf ${DOS_OBJ_DIR}/${D_NAME}.elf)
  set(map ${DOS_OBJ_DIR}/${D_NAME}.map)
  set(script ${CMAKE_SOURCE_DIR}/src/dos/raycastr.ld)
  add_custom_command(OUTPUT ${exe}
    COMMAND ${GNU_LD} -m elf_i386 -T ${script} --gc-sections --oformat elf32-i386
            -Map=${map} -o ${elf} ${objs}
    COMMAND ${OBJCOPY} -O binary ${elf} ${exe}
    COMMAND ${CMAKE_COMMAND} -DMAP=${map} -DEXE=${exe} -P ${CMAKE_SOURCE_DIR}/cmake/segsizes.cmake
    DEPENDS ${objs} ${script} ${CMAKE_SOURCE_DIR}/cmake/segsizes.cmake
    COMMENT "ld + objcopy -> ${D_NAME}" VERBATIM)
  add_custom_target(${D_NAME}_exe ALL DEPENDS ${exe})
endfunction()

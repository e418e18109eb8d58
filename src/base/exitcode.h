// exitcode.h -- RAYCASTR's errorlevels, one per kind of failure, so batch
// files and the tests can tell them apart.  Every non-zero one comes with a
// one-line message.
#pragma once

enum ExitCode : int {
    EXIT_OK = 0,
    EXIT_USAGE = 1, // bad command line
    EXIT_DATA = 2,  // a scene, PCX or recording that cannot be used
    EXIT_NO_VGA = 3,
    EXIT_WRITE = 4,    // /SHOT, /VIEW, /RECORD, /LOG, /DUMP or F12 failed
    EXIT_BREAK = 5,    // Ctrl-Break or Ctrl-C
    EXIT_FAULT = 6,    // a CPU exception: divide error (int 0), invalid opcode (int 6)
    EXIT_MEMORY = 8,   // not enough DOS memory
    EXIT_NO_386 = 255, // (asm/start.asm)
};

// index.js -- the harness API: run(opts) in either emulator.
//   opts: exe, data (or drive: a directory that becomes C: as it is, exe
//         then only names the program), args, emulator ("dosbox-x" | "dosbox074"), cputype,
//         cycles, keys (script, see keys.js), timeoutMs, readFiles,
//         finalShot, onOutput, files ([{path, contents}] added to C:);
//         DOSBox-X only: machine ([dosbox] machine=, default svga_s3), then
//         (command lines run after the program, see batch.js), layout (the
//         view and face boxes the picture waits read, picture.js; default
//         the EXE's layout.json)
//   result: title (RAYCASTR's title line, batch.js), lines (the program's other console lines), errorlevel, shellContinued,
//           raw, files {name: Buffer}, shots [{name, width, height, data}],
//           frameSizes (DOSBox-X), wallMs
"use strict";
const { runDosboxX } = require("./dosboxx");
const { runDosbox074 } = require("./dosbox074");
const image = require("./image");
const keys = require("./keys");
const batch = require("./batch");

const EMULATORS = { "dosbox-x": runDosboxX, dosbox074: runDosbox074 };

function run(opts) {
  const emulator = opts.emulator ?? "dosbox-x";
  if (!(emulator in EMULATORS)) throw new Error(`unknown emulator: ${emulator}`);
  return EMULATORS[emulator](opts);
}

module.exports = { run, ...image, ...keys, cleanText: batch.cleanText };

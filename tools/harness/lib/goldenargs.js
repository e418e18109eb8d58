// goldenargs.js -- the command line golden.js and playback.js share:
//   MODE [--host raycastr-host] [--exe RAYCASTR.EXE] [--data DIR]
//        [--emulator dosbox-x|dosbox074] [--extra "/C"] [--out DIFF_DIR]
// Defaults are the build tree under `root`; `out` defaults to root/build/<diff>.
"use strict";
const path = require("path");
const { parseArgs } = require("util");

function goldenArgs(root, diff) {
  const { values, positionals: [mode] } = parseArgs({
    allowPositionals: true,
    options: {
      host: { type: "string", default: path.join(root, "build/raycastr-host") },
      exe: { type: "string", default: path.join(root, "build/RAYCASTR.EXE") },
      data: { type: "string", default: path.join(root, "build/data") },
      emulator: { type: "string", default: "dosbox-x" }, extra: { type: "string", default: "" },
      out: { type: "string", default: path.join(root, "build", diff) },
    },
  });
  return { mode, o: values };
}

module.exports = { goldenArgs };

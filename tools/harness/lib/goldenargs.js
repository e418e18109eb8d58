// goldenargs.js -- the command line golden.js and playback.js share:
//   MODE [--host raycastr-host] [--exe RAYCASTR.EXE] [--data DIR]
//        [--emulator dosbox-x|dosbox074] [--extra "/C"] [--out DIFF_DIR]
// Defaults are the build tree under `root`; `out` defaults to root/build/<diff>.
// A mode other than host, dos or update is refused with the usage (cli.js).
"use strict";
const path = require("path");
const cli = require("./cli");

const MODES = ["host", "dos", "update"];
const EMULATORS = ["dosbox-x", "dosbox074"];

function goldenArgs(root, diff, usage) {
  const { values, positionals: [mode] } = cli.parse(usage, {
    positionals: [1, 1],
    options: {
      host: { type: "string", default: path.join(root, "build/raycastr-host") },
      exe: { type: "string", default: path.join(root, "build/RAYCASTR.EXE") },
      data: { type: "string", default: path.join(root, "build/data") },
      emulator: { type: "string", default: "dosbox-x" }, extra: { type: "string", default: "" },
      out: { type: "string", default: path.join(root, "build", diff) },
    },
  });
  if (!MODES.includes(mode)) cli.fail(usage, `no mode ${mode} (${MODES.join(", ")})`);
  if (!EMULATORS.includes(values.emulator)) cli.fail(usage, `no emulator ${values.emulator} (${EMULATORS.join(", ")})`);
  return { mode, o: values };
}

// The options part of both tools' usage.
const OPTIONS = `  --host build/raycastr-host  --exe build/RAYCASTR.EXE  --data build/data
  --emulator dosbox-x|dosbox074 (dos)  --extra "/C" (more switches, dos)  --out DIFF_DIR`;

module.exports = { goldenArgs, OPTIONS };

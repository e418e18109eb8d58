// nasm.js -- the emulator tests' own DOS programs (tests/emu/*.asm) as .COM
// files: nasm -t -f bin, with tests/emu/ (hexdigit.inc), asm/ (tasm.inc,
// pc.inc) and the EXE's object directory (layout.inc, the numbers the asm
// shares with the C++: docs/asm.md) on the include path.
"use strict";
const fs = require("fs");
const os = require("os");
const path = require("path");
const { execFileSync } = require("child_process");

// NAME.asm -> the bytes of NAME.COM; exe = the RAYCASTR.EXE under test,
// whose build left its layout.inc in dos/RAYCASTR.EXE.obj beside it.
function dosCom(name, exe) {
  const layout = path.join(path.dirname(exe), "dos", "RAYCASTR.EXE.obj");
  if (!fs.existsSync(path.join(layout, "layout.inc"))) {
    throw new Error(`${name}.asm needs layout.inc: not in ${layout} (the build of ${exe})`);
  }
  const out = path.join(fs.mkdtempSync(path.join(os.tmpdir(), `${name}-`)), `${name.toUpperCase()}.COM`);
  const includes = [__dirname, path.join(__dirname, "../../asm"), layout].flatMap((d) => ["-i", d + "/"]);
  execFileSync("nasm", ["-t", "-f", "bin", ...includes, path.join(__dirname, `${name}.asm`), "-o", out]);
  return fs.readFileSync(out);
}

module.exports = { dosCom };

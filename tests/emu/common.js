// common.js -- shared by the emulator tests, which run on Node's own test
// runner (node:test, node:assert): the command line, the harness and the
// check of the ESC report.
"use strict";
const assert = require("node:assert/strict");
const path = require("path");

const harness = require(path.join(__dirname, "../../tools/harness/lib"));

// node TEST.js EXE DATA_DIR
function paths() {
  const [exe, data] = process.argv.slice(2);
  if (!exe || !data) {
    console.error(`usage: node ${path.basename(process.argv[1])} RAYCASTR.EXE DATA_DIR`);
    process.exit(2);
  }
  return { exe, data };
}

// The ESC report's first six lines -> numbers, or null if they do not match.
const REPORT = [
  /^Raycasting Performance$/, /^-{22}$/, /^Memory: (\d+)k$/, /^Frames: (\d+)$/,
  /^ Ticks: (\d+)$/, /^Frame rate: +(\d+\.\d\d) f\/s$/,
];

function parseReport(lines) {
  const m = REPORT.map((re, i) => re.exec(lines[i] ?? ""));
  if (m.some((x) => !x)) return null;
  return { memory: +m[2][1], frames: +m[3][1], ticks: +m[4][1], fps: +m[5][1] };
}

// The report's Position line ("" if none), found by its name: other lines
// (Shown) come between it and the first six.
function positionLine(lines) {
  return lines.find((l) => l.startsWith("Position: ")) ?? "";
}

// Key steps shared by the tests (tools/harness/lib/keys.js).  The program
// hooks int 9 (and flushes the BIOS key buffer) and opens the mouse before
// it shows its first frame: a key sent before that frame may be lost.
const DRAWN = { waitDrawn: true, why: "keys for the program follow its first frame (int 9 hooked)" };
// A count to report needs frames and timer ticks: two face frames are 18.
const RUNNING = { waitFaces: 2, why: "the report's Frames and Ticks need the program to have run" };
// DOSBox-X's last picture can lag the console: the final screenshot waits
// for two more pictures after the batch's end (text mode's cursor blinks).
const SETTLE = [{ waitFor: "@@END@@" }, { waitFrames: 2, why: "the final screenshot shows the screen after the batch's end" }];

// BIOS timer: 1193182 / 65536 ticks per second.
const TICKS_PER_SECOND = 18.2065;

// Asserts the report's six lines, Frames (= `frames` when given), Ticks, the
// frame rate they imply and the free memory.
function checkReport(lines, { frames } = {}) {
  const r = parseReport(lines);
  assert.ok(r !== null, `report has its six lines: ${JSON.stringify(lines.slice(0, 6))}`);
  assert.ok(r.frames > 0 && (frames === undefined || r.frames === frames), `Frames ${r.frames}`);
  assert.ok(r.ticks > 0, `Ticks ${r.ticks} > 0`);
  const expected = (r.frames * TICKS_PER_SECOND) / r.ticks;
  assert.ok(Math.abs(r.fps - expected) <= 0.01, `Frame rate ${r.fps} = Frames*18.2065/Ticks (${expected.toFixed(3)})`);
  // 220k, not 300k: the render plan's drawers (docs/effects.md: flat, lit, the
  // C++ references and their /SELFTEST) made the EXE 5 KB larger, and the
  // compiled scalers for clipped slices (src/dos/scale.cpp) take one
  // 64 KB DOS segment (allocated at the first frame, refilled in place when the
  // height scale changes) and a 1.8 KB offset table: the demo scene reports
  // 230k (295k before them).  A lit scene's colormap takes 4.6 KB more.  The
  // floor leaves 10k for the program's own growth.
  assert.ok(r.memory >= 220 && r.memory <= 640, `Memory ${r.memory}k within 220k..640k`);
}

module.exports = { harness, paths, checkReport, parseReport, positionLine, TICKS_PER_SECOND, DRAWN, RUNNING, SETTLE };

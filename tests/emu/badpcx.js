// badpcx.js -- malformed PCX files as a scene's texture (or face frame):
// each is refused with a one-line message naming the file and what is
// wrong, a non-zero errorlevel, text mode kept and the shell going on.
// ctest: timeout 210
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { dataFile, expectRefusal } = require("./refusal");

const WOOD = dataFile("WOOD.PCX");
const HEADER = 128;

// WOOD.PCX with header byte `at` set to `v`.
function withByte(at, v) {
  const b = Buffer.from(WOOD);
  b[at] = v;
  return b;
}
// Deterministic junk that does not start with the PCX manufacturer byte 10.
const garbage = Buffer.from(Array.from({ length: 600 }, (_, i) => (i * 151 + 77) & 0xff));
// Two runs of 63 in a 64-byte line: the second crosses into the next row.
const runPast = Buffer.concat([WOOD.subarray(0, HEADER), Buffer.from([0xff, 0x30, 0xff, 0x30]), WOOD.subarray(HEADER + 4)]);

const CASES = [
  { label: "PCX truncated", bad: WOOD.subarray(0, 2000), why: /: truncated RLE data$/ },
  { label: "PCX header truncated", bad: WOOD.subarray(0, 60), why: /: truncated header$/ },
  { label: "PCX not 8-bit", bad: withByte(3, 4), why: /: not 8 bits per pixel$/ },
  { label: "PCX not version 5", bad: withByte(1, 3), why: /: not version 5$/ },
  { label: "texture not 64x64", bad: dataFile("FACE1.PCX"), why: /: not 64x64$/ },
  { label: "RLE run past the end of a line", bad: runPast, why: /: RLE run past end of line$/ },
  { label: "PCX without palette", bad: WOOD.subarray(0, WOOD.length - 769), why: /: no 256-colour palette$/ },
  { label: "PCX palette truncated", bad: WOOD.subarray(0, WOOD.length - 400), why: /: truncated palette$/ },
  { label: "PCX garbage", bad: garbage, why: /: not a PCX file$/ },
];

// FIG1.SCN with WOOD.PCX (style 2) replaced by BAD.PCX, all in C:\BAD.
const FIG1 = dataFile("FIG1.SCN").toString("latin1").replace("texture 2 WOOD.PCX", "texture 2 BAD.PCX");
const dir = (files) => [["FIG1.SCN", Buffer.from(FIG1, "latin1")], ["BRICK.PCX", dataFile("BRICK.PCX")],
  ...[1, 2, 3, 4, 5].map((n) => [`FACE${n}.PCX`, dataFile(`FACE${n}.PCX`)]), ...files]
  .map(([name, contents]) => ({ path: `BAD/${name}`, contents }));

test("badpcx", async (t) => {
  for (const c of CASES)
    await t.test(c.label, () => expectRefusal({ label: c.label, args: "BAD\\FIG1.SCN", files: dir([["BAD.PCX", c.bad]]),
      names: "BAD\\BAD.PCX", why: c.why }));
  // A 64x64 texture where the first face frame should be.
  await t.test("face not 50x45", () => expectRefusal({ label: "face not 50x45", args: "BAD\\FIG1.SCN",
    files: dir([["BAD.PCX", WOOD], ["FACE1.PCX", WOOD]]), names: "BAD\\FACE1.PCX", why: /: not 50x45$/ }));
});

// vectors.js -- RAYCASTR gives back every interrupt vector it takes (int 8,
// int 9, int 1Bh, int 23h) however it ends: VEC.COM (tests/emu/vectors.asm,
// assembled here with nasm) prints the four vectors before and after a run
// that ends with ESC, one stopped by Ctrl-Break, one refused after mode 13h
// and the handlers were set up (a missing recording) and one out of memory.
// ctest: timeout 150
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { harness, paths, DRAWN } = require("./common");
const { vecCom } = require("./probe");

const CTRL = 341, PAUSE = 284;
const CASES = [
  { label: "ESC", args: "", level: 0, keys: [DRAWN, { tap: "ESC" }] },
  { label: "Ctrl-Break", args: "", level: 5, keys: [DRAWN, { press: CTRL },
    { hold: PAUSE, shows: "stopped by Ctrl-Break", why: "Ctrl-Break reached the program's int 9" }, { release: CTRL }] },
  { label: "missing recording", args: "/PLAY:NOSUCH.RCR", level: 2, keys: [] },
  { label: "out of memory", args: "/RESERVE:600", level: 8, keys: [] },
];

test("vectors", async (t) => {
  const files = [{ path: "VEC.COM", contents: vecCom(paths().exe) }];
  for (const c of CASES) await t.test(c.label, async () => {
    const r = await harness.run({ ...paths(), args: c.args, cycles: "fixed 20000", timeoutMs: 90000, files,
      before: ["VEC.COM"], then: ["VEC.COM"], keys: c.keys });
    const seen = harness.cleanText(r.raw).split("\n").filter((l) => /^VEC( [0-9A-F]{4}:[0-9A-F]{4}){4}$/.test(l));
    assert.equal(r.errorlevel, c.level, `${c.label}: errorlevel ${r.errorlevel} = ${c.level}`);
    assert.ok(seen.length === 2 && seen[0] === seen[1], `${c.label}: int 8/9/1Bh/23h before and after: ${JSON.stringify(seen)}`);
  });
});

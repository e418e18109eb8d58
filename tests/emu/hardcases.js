// hardcases.js -- DOSBox-X: a sample of the hard-case suite (docs/accuracy.md:
// the scene suite of tests/unit/test_scenes.cpp), drawn by the accuracy tool
// from the same generator (tools/accuracy/hard_cases.h: scene_sample, 40 POVs
// over FIG1, DEMO and HARD and every kind), cast by RAYCASTR.EXE with the asm
// GenView (the default) and with the C++ one (/C): each /VIEW must be the one
// raycastr-host writes, byte for byte.  Every other case also with /P:float
// (its 387 asm and its C++, IEEE double at 53-bit precision) against the
// host's /P:float (SSE2 double).
//   node hardcases.js RAYCASTR.EXE DATA_DIR RAYCASTR-HOST ACCURACY
// ctest: timeout 300 args EXE DATA HOST ACCURACY
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const fs = require("fs");
const os = require("os");
const path = require("path");
const { execFileSync } = require("child_process");
const { harness } = require("./common");

const [exe, data, host, accuracy] = process.argv.slice(2);
const SAMPLE = 40;
const KINDS = 5; // corner x diagonal, boundary x axis, near-axial, grazing, near face

// "MAP x y angle kind" lines, angle in 1/4 degrees.
function sample() {
  return execFileSync(accuracy, ["--list", data, String(SAMPLE)], { encoding: "utf8" }).trim().split("\n")
    .map((l) => { const [scene, x, y, a, ...kind] = l.split(" "); return { scene, pov: `${x},${y},${+a / 4}`, kind: kind.join(" ") }; });
}

test("hardcases", async (t) => {
  const cases = sample();
  assert.equal(cases.length, SAMPLE, "the accuracy tool lists the whole sample");
  assert.equal(new Set(cases.map((c) => c.scene)).size, 3, "every shipped map");
  assert.equal(new Set(cases.map((c) => c.kind)).size, KINDS, "every kind");
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), "hardcases-"));
  const runs = [];
  const hostView = (c, n, variant) => { // the host's one cast (C++) is what both DOS paths must give
    const out = path.join(tmp, `H${n}${variant ? "F" : ""}.TXT`);
    execFileSync(host, [`data/${c.scene}`, `/POV:${c.pov}`, ...(variant ? [variant] : []), `/VIEW:${out}`],
      { cwd: path.dirname(data) });
    return fs.readFileSync(out);
  };
  cases.forEach((c, n) => {
    const expected = hostView(c, n, "");
    for (const p of ["", "/C"]) runs.push({ ...c, p, expected, file: `V${runs.length}.TXT` });
    if (n % 2) return;
    const floatView = hostView(c, n, "/P:float");
    for (const p of ["/P:float", "/P:float /C"]) runs.push({ ...c, p, expected: floatView, file: `V${runs.length}.TXT` });
  });
  assert.ok(runs.some((r) => r.p === "/P:float") && runs.some((r) => r.p === "/P:float /C"), "float, asm and C++");
  const cmd = (r) => `RAYCASTR.EXE DATA\\${r.scene} /POV:${r.pov} ${r.p} /VIEW:${r.file}`;
  const [first, ...rest] = runs;
  const res = await harness.run({ exe, data, cycles: "fixed 50000", timeoutMs: 100000,
    args: `DATA\\${first.scene} /POV:${first.pov} ${first.p} /VIEW:${first.file}`,
    then: rest.map(cmd), readFiles: runs.map((r) => r.file) });
  for (const r of runs)
    await t.test(`${r.scene} /POV:${r.pov} ${r.p || "(asm)"} (${r.kind})`, () => {
      const got = res.files[r.file];
      assert.ok(got && got.equals(r.expected), `${r.scene} /POV:${r.pov} ${r.p || "(asm)"}: /VIEW equals raycastr-host's`);
    });
});

// lit320.js -- RC320160.EXE (the 320x160 benchmark build), whose frame
// segment has no room for the colormap, keeps it in DGROUP (docs/effects.md):
// a lit scene loads and its asm frame equals the C++ one (/C) byte for byte,
// and /SELFTEST (every lit drawer, asm against C++) finds no mismatch.
// ctest: timeout 630
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const path = require("path");
const { harness, paths } = require("./common");

const exe = () => path.join(path.dirname(path.resolve(paths().exe)), "RC320160.EXE");

async function shot(scene, extra) {
  const r = await harness.run({ exe: exe(), data: paths().data, args: `DATA\\${scene} /POV:1088,768,45 /SHOT:S.PCX ${extra}`,
    cycles: "fixed 50000", timeoutMs: 90000, readFiles: ["S.PCX"] });
  return { level: r.errorlevel, lines: r.lines, pcx: r.files["S.PCX"] };
}

test("lit320", async (t) => {
  for (const scene of ["DEMOLIT.SCN", "DEMOFOG.SCN", "DEMOFLSH.SCN"]) await t.test(scene, async () => {
    const asm = await shot(scene, ""), cpp = await shot(scene, "/C");
    assert.ok(asm.level === 0 && cpp.level === 0, `${scene}: errorlevels ${asm.level}, ${cpp.level}: ${asm.lines.join(" / ")}`);
    assert.ok(asm.pcx && cpp.pcx && asm.pcx.equals(cpp.pcx), `${scene}: the asm frame equals the C++ one`);
  });
  await t.test("/SELFTEST", async () => {
    const r = await harness.run({ exe: exe(), data: paths().data, args: "/SELFTEST", cycles: "max", timeoutMs: 240000 });
    const m = /^SELFTEST: (\d+) rays, (\d+) frames, (\d+) mismatches$/.exec(r.lines.find((l) => l.startsWith("SELFTEST:")) ?? "");
    assert.ok(m !== null, `summary line: ${JSON.stringify(r.lines)}`);
    assert.ok(+m[2] >= 50, `${m[2]} frames >= 50`);
    assert.equal(+m[3], 0, `${m[3]} mismatches: ${r.lines.join(" / ")}`);
    assert.equal(r.errorlevel, 0, `errorlevel ${r.errorlevel} = 0`);
  });
});

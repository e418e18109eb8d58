// viewsizes.js -- the benchmark-only builds RC16080.EXE (160x80) and
// RC320160.EXE (320x160) next to RAYCASTR.EXE: each renders a frame with its
// assembly routines equal, byte for byte, to the same frame through the C++
// ones (/C), so docs/performance.md's view-size rows compare like with like.
// ctest: timeout 60
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const path = require("path");
const { harness, paths } = require("./common");

async function shot(exe, extra) {
  const r = await harness.run({ exe, data: paths().data, args: `/POV:1088,768,45 /SHOT:S.PCX ${extra}`,
    cycles: "fixed 50000", timeoutMs: 30000, readFiles: ["S.PCX"] });
  return { level: r.errorlevel, pcx: r.files["S.PCX"] };
}

test("viewsizes", async (t) => {
  for (const name of ["RC16080.EXE", "RC320160.EXE"]) await t.test(name, async () => {
    const exe = path.join(path.dirname(path.resolve(paths().exe)), name);
    const asm = await shot(exe, ""), cpp = await shot(exe, "/C");
    assert.ok(asm.level === 0 && cpp.level === 0, `${name}: errorlevels ${asm.level}, ${cpp.level}`);
    assert.ok(asm.pcx && cpp.pcx && asm.pcx.equals(cpp.pcx), `${name}: the asm frame equals the C++ one`);
  });
});

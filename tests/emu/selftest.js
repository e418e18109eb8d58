// selftest.js -- DOSBox-X: RAYCASTR /SELFTEST runs the 386 assembly
// routines against the C++ ones over the demo scene and finds no mismatch
// (errorlevel 0).  That the comparison catches wrong routines is shown on
// the host (tests/unit/test_selftest.cpp).
// ctest: timeout 180
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { harness, paths } = require("./common");

test("selftest", async () => {
  const r = await harness.run({ ...paths(), args: "/SELFTEST", cycles: "fixed 50000", timeoutMs: 120000 });
  const line = r.lines.find((l) => l.startsWith("SELFTEST:")) ?? "";
  const m = /^SELFTEST: (\d+) rays, (\d+) frames, (\d+) mismatches$/.exec(line);
  assert.ok(m !== null, `summary line: ${JSON.stringify(r.lines)}`);
  assert.ok(+m[1] >= 10000, `${m[1]} ray cases >= 10000`);
  assert.ok(+m[2] >= 50, `${m[2]} frames >= 50`);
  assert.equal(+m[3], 0, `${m[3]} mismatches`);
  assert.ok(r.lines[0] === line, `nothing before the summary: ${JSON.stringify(r.lines.slice(0, 3))}`);
  assert.equal(r.errorlevel, 0, `errorlevel ${r.errorlevel} = 0`);
  assert.ok(r.shellContinued, "the shell ran the next command");
});

// dosbox074.js -- the second emulator: Debian's DOSBox 0.74, headless.
// /FRAMES:20 ends the run without keys; the report and errorlevel 0 follow.
// ctest: timeout 45
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { harness, paths, checkReport } = require("./common");

test("dosbox074", async () => {
  const r = await harness.run({ ...paths(), emulator: "dosbox074", args: "/FRAMES:20", timeoutMs: 90000 });
  checkReport(r.lines, { frames: 20 });
  assert.equal(r.errorlevel, 0, `errorlevel ${r.errorlevel} = 0`);
  assert.ok(r.shellContinued, "the shell ran the next command");
});

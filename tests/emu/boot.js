// boot.js -- DOSBox-X: RAYCASTR.EXE runs in mode 13h until ESC reaches its
// int 9 handler, then prints the report, exits 0 and the shell carries on in
// text mode.  Cycles stay at 3000 because the report's f/s is checked.  ESC
// follows the first frame: the handler is installed only after start-up work.
// ctest: timeout 120
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { harness, paths, checkReport, DRAWN, RUNNING } = require("./common");

test("boot", async () => {
  const r = await harness.run({
    ...paths(), cycles: "fixed 3000", timeoutMs: 90000, finalShot: true,
    keys: [DRAWN, RUNNING, { shot: "running" }, { tap: "ESC" }],
  });
  const [running, final] = r.shots;
  assert.ok(running.width === 640 && running.height === 400, `mode 13h while running (${running.width}x${running.height})`);
  checkReport(r.lines);
  assert.equal(r.errorlevel, 0, `errorlevel ${r.errorlevel} = 0`);
  assert.ok(r.shellContinued, "the shell ran the next command");
  assert.ok(final.width === 720, `text mode afterwards (${final.width}x${final.height})`);
});

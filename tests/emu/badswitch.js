// badswitch.js -- an unknown switch is refused with errorlevel 1.
// ctest: timeout 60
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { harness, paths } = require("./common");

test("badswitch", async () => {
  const r = await harness.run({ ...paths(), args: "/NOSUCH", cycles: "fixed 50000", timeoutMs: 90000 });
  assert.ok(/^RAYCASTR: unknown switch/.test(r.lines[0]), `message: ${JSON.stringify(r.lines)}`);
  assert.equal(r.errorlevel, 1, `errorlevel ${r.errorlevel} = 1`);
  assert.ok(r.shellContinued, "the shell ran the next command");
});

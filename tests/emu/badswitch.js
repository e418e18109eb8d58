// badswitch.js -- an unknown switch is refused with errorlevel 1.
"use strict";
const { harness, paths, test } = require("./common");

test("badswitch", async (check) => {
  const r = await harness.run({ ...paths(), args: "/NOSUCH", cycles: "fixed 50000", timeoutMs: 30000 });
  check(/^RAYCASTR: unknown switch/.test(r.lines[0]), `message: ${JSON.stringify(r.lines)}`);
  check(r.errorlevel === 1, `errorlevel ${r.errorlevel} = 1`);
  check(r.shellContinued, "the shell ran the next command");
});

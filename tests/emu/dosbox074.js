// dosbox074.js -- the second emulator: Debian's DOSBox 0.74, headless.
// /FRAMES:20 ends the run without keys; the report and errorlevel 0 follow.
"use strict";
const { harness, paths, test, checkReport } = require("./common");

test("dosbox074", async (check) => {
  const r = await harness.run({ ...paths(), emulator: "dosbox074", args: "/FRAMES:20", timeoutMs: 30000 });
  checkReport(check, r.lines, { frames: 20 });
  check(r.errorlevel === 0, `errorlevel ${r.errorlevel} = 0`);
  check(r.shellContinued, "the shell ran the next command");
});

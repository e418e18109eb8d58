// realkeys.js -- DOSBox 0.74 in a window on Xvfb: real X key events typed by
// xdotool reach RAYCASTR's int 9 handler.  Holding Up moves the view east
// from the demo maze's start (224,288 facing 0.00); ESC ends the run and the
// report's last line gives the position.  Without Xvfb or xdotool the test
// is skipped (exit 77, CTest's SKIP_RETURN_CODE), never passed.
// ctest: timeout 120 skip77
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { harness, paths, checkReport } = require("./common");
const { missingTools } = require("../../tools/harness/lib/xwindow");

const SKIP = 77;
const missing = missingTools();
if (missing.length) {
  console.log(`SKIP realkeys: ${missing.join(" and ")} not installed (apt-get install xvfb xdotool)`);
  process.exit(SKIP);
}

test("realkeys", async () => {
  // The script starts when the batch runs the program; the wait covers the
  // scene load before the int 9 handler is installed.
  const r = await harness.run({
    ...paths(), emulator: "dosbox074", cycles: "fixed 20000", timeoutMs: 60000,
    keys: [{ wait: 3000 }, { hold: "UP", ms: 1500 }, { wait: 300 }, { hold: "ESC", ms: 150 }],
  });
  checkReport(r.lines);
  const pos = /^Position: (\d+) (\d+) (\d+\.\d\d)$/.exec(r.lines[6] ?? "");
  assert.ok(pos !== null, `position line: ${r.lines[6]}`);
  assert.ok(+pos[1] > 224, `Up moved the view east: x ${pos[1]} > 224`);
  assert.ok(+pos[2] === 288 && pos[3] === "0.00", `along its line, still facing 0.00: y ${pos[2]}, ${pos[3]} degrees`);
  assert.equal(r.errorlevel, 0, `errorlevel ${r.errorlevel} = 0`);
  assert.ok(r.shellContinued, "the shell ran the next command");
});

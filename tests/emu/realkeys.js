// realkeys.js -- DOSBox 0.74 in a window on Xvfb: real X key events typed by
// xdotool reach RAYCASTR's int 9 handler.  Up, pressed as the batch starts
// the program and held until the program has ended by itself (/FRAMES:300),
// moves the view east from the demo maze's start (224,288 facing 0.00); the
// report gives the position; and ESC, held the same way in a run with no
// /FRAMES, ends it with the report.  Each key is held from before int 9 is
// hooked (the X server repeats it while held), so no wait guesses when the
// program is ready.  Without Xvfb or xdotool the test is skipped (exit 77, CTest's
// SKIP_RETURN_CODE), never passed.
// ctest: timeout 400 skip77
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { harness, paths, checkReport, positionLine } = require("./common");
const { missingTools } = require("../../tools/harness/lib/xwindow");

const SKIP = 77;
const missing = missingTools();
if (missing.length) {
  console.log(`SKIP realkeys: ${missing.join(" and ")} not installed (apt-get install xvfb xdotool)`);
  process.exit(SKIP);
}

// The script starts when the batch runs the program; the timeout is a
// safety net for a run that makes no progress, its message names the step
// waited for.
test("realkeys", async (t) => {
  await t.test("Up", up);
  await t.test("ESC", async () => {
    const r = await harness.run({
      ...paths(), emulator: "dosbox074", cycles: "fixed 20000", timeoutMs: 300000,
      keys: [{ press: "ESC" }, { waitFor: "@@EL=" }, { release: "ESC" }],
    });
    assert.equal(r.lines[0], "Raycasting Performance", `ESC ended the run with the report: ${JSON.stringify(r.lines)}`);
    assert.equal(r.errorlevel, 0, `errorlevel ${r.errorlevel} = 0`);
    assert.ok(r.shellContinued, "the shell ran the next command");
  });
});

async function up() {
  const r = await harness.run({
    ...paths(), emulator: "dosbox074", args: "/FRAMES:300", cycles: "fixed 20000", timeoutMs: 300000,
    keys: [{ press: "UP" }, { waitFor: "@@EL=" }, { release: "UP" }],
  });
  checkReport(r.lines);
  const pos = /^Position: (\d+) (\d+) (\d+\.\d\d)$/.exec(positionLine(r.lines));
  assert.ok(pos !== null, `position line: ${positionLine(r.lines)}`);
  assert.ok(+pos[1] > 224, `Up moved the view east: x ${pos[1]} > 224`);
  assert.ok(+pos[2] === 288 && pos[3] === "0.00", `along its line, still facing 0.00: y ${pos[2]}, ${pos[3]} degrees`);
  assert.equal(r.errorlevel, 0, `errorlevel ${r.errorlevel} = 0`);
  assert.ok(r.shellContinued, "the shell ran the next command");
}

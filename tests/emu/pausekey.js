// pausekey.js -- DOSBox-X: the Pause key sends E1 1D 45 E1 9D C5, six bytes
// the int 9 handler must swallow whole (its second E1 included) and nothing
// after them: a RIGHT arrow held right after Pause still turns the view.
// Before the fix the second E1 restarted the skip count, so the arrow's
// make code was swallowed and the view never turned.
// The burst: Pause pressed PRESSES times with no pause between, then ESC,
// at 1000 cycles.  The emulator's keyboard buffer overflows and drops bytes
// of the sequences, so the handler sees lone E1s; it must skip only the bytes that
// go on matching E1 1D 45 E1 9D C5, and the ESC after the burst must end
// the run (before the fix a lone E1 dropped the next five bytes whatever
// they were, and the ESC was lost).
// ctest: timeout 90
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { harness, paths, checkReport } = require("./common");

const PRESSES = 200;

test("pausekey", async (t) => {
  await t.test("RIGHT after Pause", async () => {
    const r = await harness.run({
      ...paths(), args: "/POV:224,288,0", cycles: "fixed 20000", timeoutMs: 60000,
      keys: [{ waitVideo: "640x400" }, { wait: 500 }, { hold: "PAUSE", ms: 100 }, { wait: 300 },
        { hold: "RIGHT", ms: 600 }, { wait: 300 }, { hold: "ESC", ms: 150 }],
    });
    checkReport(r.lines);
    assert.equal(r.errorlevel, 0);
    const m = /^Position: (\d+) (\d+) (\d+\.\d\d)$/.exec(r.lines[6] ?? "");
    assert.ok(m, `position line ${JSON.stringify(r.lines[6])}`);
    const deg = +m[3];
    assert.ok(deg > 0 && deg < 90, `RIGHT after Pause turned the view (south of east): ${deg} degrees`);
  });
  await t.test(`ESC after ${PRESSES} Pause presses`, async () => {
    const burst = Array.from({ length: PRESSES }, () => [{ press: "PAUSE" }, { release: "PAUSE" }]).flat();
    const r = await harness.run({
      ...paths(), args: "/POV:224,288,0", cycles: "fixed 1000", timeoutMs: 60000,
      keys: [{ waitVideo: "640x400" }, { wait: 500 }, ...burst, { wait: 300 }, { hold: "ESC", ms: 150 }],
    }).catch((e) => assert.fail(`the ESC after the burst was lost, the run never ended: ${e.message.split("\n")[0]}`));
    assert.equal(r.errorlevel, 0, `the ESC after the burst ended the run: errorlevel ${r.errorlevel}, ${JSON.stringify(r.lines)}`);
    checkReport(r.lines);
  });
});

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
// ctest: timeout 120
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { harness, paths, checkReport, positionLine, DRAWN, RUNNING } = require("./common");

const PRESSES = 200;

test("pausekey", async (t) => {
  await t.test("RIGHT after Pause", async () => {
    const r = await harness.run({
      ...paths(), args: "/POV:224,288,0", cycles: "fixed 20000", timeoutMs: 90000,
      keys: [DRAWN, { tap: "PAUSE" }, { hold: "RIGHT", views: 3, why: "RIGHT after Pause turned the view" }, { tap: "ESC" }],
    });
    checkReport(r.lines);
    assert.equal(r.errorlevel, 0);
    const m = /^Position: (\d+) (\d+) (\d+\.\d\d)$/.exec(positionLine(r.lines));
    assert.ok(m, `position line ${JSON.stringify(positionLine(r.lines))}`);
    const deg = +m[3];
    assert.ok(deg > 0 && deg < 90, `RIGHT after Pause turned the view (south of east): ${deg} degrees`);
  });
  await t.test(`ESC after ${PRESSES} Pause presses`, async () => {
    const burst = Array.from({ length: PRESSES }, () => [{ press: "PAUSE" }, { release: "PAUSE" }]).flat();
    const r = await harness.run({
      ...paths(), args: "/POV:224,288,0", cycles: "fixed 1000", timeoutMs: 90000,
      // The burst follows frames of the running program (before its first
      // frame the keys reach the BIOS and are flushed).  ESC ends a pause
      // only while it is down (the pause loop reads its state), so it is
      // held, for host time on purpose: under the emulated keyboard's 500 ms
      // typematic delay (a repeat would hide a dropped make code), which
      // host time keeps, as the emulator at fixed cycles never runs ahead of
      // real time; held until the run ended, it would repeat.
      keys: [DRAWN, RUNNING, ...burst, { hold: "ESC", ms: 150 }],
    }).catch((e) => assert.fail(`the ESC after the burst was lost, the run never ended: ${e.message.split("\n")[0]}`));
    assert.equal(r.errorlevel, 0, `the ESC after the burst ended the run: errorlevel ${r.errorlevel}, ${JSON.stringify(r.lines)}`);
    checkReport(r.lines);
  });
});

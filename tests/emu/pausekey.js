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
// ESC tapped while paused ends the run, as ESC does while playing (the
// pause loop once read ESC's state, not its hit: a tap was missed and the
// program stayed paused).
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
      // frame the keys reach the BIOS and are flushed); ESC is tapped, so
      // no typematic repeat can stand in for a dropped make code.
      keys: [DRAWN, RUNNING, ...burst, { tap: "ESC" }],
    }).catch((e) => assert.fail(`the ESC after the burst was lost, the run never ended: ${e.message.split("\n")[0]}`));
    assert.equal(r.errorlevel, 0, `the ESC after the burst ended the run: errorlevel ${r.errorlevel}, ${JSON.stringify(r.lines)}`);
    checkReport(r.lines);
  });
  // The pause must have begun before ESC comes, which only the report
  // tells (a paused program draws nothing): the report's Paused ticks.  A
  // host too busy to have run the Pause before ESC shows none; then the
  // case is tried again, the wait longer.
  await t.test("ESC tapped while paused", async () => {
    let paused = 0, tried = [];
    for (const ms of [500, 2000, 8000]) {
      const r = await harness.run({
        ...paths(), args: "/POV:224,288,0", cycles: "fixed 3000", timeoutMs: 90000,
        keys: [DRAWN, RUNNING, { tap: "PAUSE" }, { wait: ms }, { tap: "ESC" }],
      }).catch((e) => assert.fail(`ESC tapped while paused was missed, the run never ended: ${e.message.split("\n")[0]}`));
      assert.equal(r.errorlevel, 0, `ESC ended the paused run: errorlevel ${r.errorlevel}, ${JSON.stringify(r.lines)}`);
      checkReport(r.lines);
      paused = +(/^Paused: (\d+) ticks/m.exec(r.lines.join("\n"))?.[1] ?? 0);
      tried.push(`${ms} ms: ${paused} ticks`);
      if (paused > 0) break;
    }
    assert.ok(paused > 0, `the pause began before ESC in one of the tries (${tried.join(", ")})`);
  });
});

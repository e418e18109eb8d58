// badargs.js -- bad command lines are refused with a one-line message naming
// the argument, errorlevel 1, text mode kept and the shell going on.  Then
// the BIOS keyboard: after a refused run, after a run that hooked int 9 and
// after an error once mode 13h is set and int 8/9 are hooked (/PLAY of a
// missing file), a key typed at a program reading int 16h arrives (int 9 was
// given back) and the screen is in text mode again.
// ctest: timeout 270
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { expectRefusal, keyAfter } = require("./refusal");

const LONG = `DATA\\${"X".repeat(70)}.SCN`;
const CASES = [
  { arg: "/NOSUCH", why: /unknown switch/ },
  { arg: "/POV:1x,96,0", why: /bad value in/ },
  { arg: "/POV:96,96,east", why: /bad value in/ },
  { arg: "/POV:96,96", why: /bad value in/ },
  { arg: "/POV:5000,96,0", why: /bad value in/ },
  { arg: "/FRAMES:12q", why: /bad value in/ },
  { arg: "/POV:10,10,0", names: "/POV", why: /is inside a wall$/ },
  { arg: LONG, why: /: file name longer than 64 characters$/ },
  { arg: `/SHOT:${"Y".repeat(70)}.PCX`, names: `${"Y".repeat(70)}.PCX`, why: /: file name longer than 64 characters$/ },
];

test("badargs", async (t) => {
  for (const c of CASES) {
    const label = c.arg.slice(0, 20);
    await t.test(label, () => expectRefusal({ label, args: c.arg, names: c.names ?? c.arg, why: c.why, level: 1 }));
  }
  await t.test("after a refused scene", () => keyAfter("after a refused scene", "DATA\\NOSUCH.SCN", 2));
  await t.test("after /FRAMES:5 (int 9 hooked)", () => keyAfter("after /FRAMES:5 (int 9 hooked)", "DATA\\FIG1.SCN /FRAMES:5", 0));
  // The recording is opened after mode 13h, int 8 and int 9 (too briefly
  // for DOSBox-X to draw a frame of mode 13h).
  await t.test("after /PLAY:NOSUCH.RPL", async () => {
    const r = await keyAfter("after /PLAY:NOSUCH.RPL", "DATA\\FIG1.SCN /PLAY:NOSUCH.RPL", 2);
    assert.ok(r.lines.length === 1 && /^RAYCASTR: NOSUCH\.RPL: file not found$/.test(r.lines[0]),
      `missing recording: one line ${JSON.stringify(r.lines)}`);
  });
});

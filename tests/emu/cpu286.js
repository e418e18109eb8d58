// cpu286.js -- DOSBox-X as a 286: RAYCASTR refuses with a message and a
// non-zero errorlevel and never touches video: the screen never changes size
// and the shell's banner (blue, top row) is still there afterwards, which a
// mode set would have cleared.  (The first frame size is the emulator's
// own start-up screen; only mode 13h's 640x400 would betray the program.)
// ctest: timeout 90
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { harness, paths, SETTLE } = require("./common");

// Share of blue pixels in the upper half of a 720x400 text screen.
function blueShare({ data, width }) {
  let blue = 0, all = 0;
  for (let p = 20 * width; p < 200 * width; p++, all++)
    if (data[p * 4 + 2] > 128 && data[p * 4] < 64 && data[p * 4 + 1] < 64) blue++;
  return blue / all;
}


test("cpu286", async () => {
  const r = await harness.run({
    ...paths(), cputype: "286", cycles: "fixed 50000", timeoutMs: 90000, finalShot: true, keys: SETTLE,
  });
  const shot = r.shots[0];
  assert.ok(r.lines[0] === "RAYCASTR needs a 386 or better.", `refusal line: ${JSON.stringify(r.lines)}`);
  assert.ok(r.errorlevel !== null && r.errorlevel !== 0, `errorlevel ${r.errorlevel} is non-zero`);
  assert.ok(r.shellContinued, "the shell ran the next command");
  assert.ok(shot.width === 720 && shot.height === 400, `text mode screen (${shot.width}x${shot.height})`);
  assert.ok(!r.frameSizes.some(([w, h]) => w === 640 && h === 400), `never mode 13h: ${JSON.stringify(r.frameSizes)}`);
  const share = blueShare(shot);
  assert.ok(share > 0.1, `banner still on screen, no mode set cleared it (${(share * 100).toFixed(0)} % blue)`);
});

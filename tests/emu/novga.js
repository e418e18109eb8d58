// novga.js -- DOSBox-X as a CGA or Hercules machine: RAYCASTR says it needs
// a VGA, exits non-zero and leaves the text screen as it was: the screen
// never changes size and the emulator's banner at the top is still there,
// which any mode set would have cleared.
// ctest: timeout 120
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { harness, paths, SETTLE } = require("./common");


// Share of lit pixels in the top 40 % of the screen (the banner's text).
function litShare({ data, width, height }) {
  let lit = 0;
  const n = Math.floor(height * 0.4) * width;
  for (let p = 0; p < n; p++) if (data[p * 4] | data[p * 4 + 1] | data[p * 4 + 2]) lit++;
  return lit / n;
}

test("novga", async (t) => {
  for (const machine of ["cga", "hercules"]) await t.test(machine, async () => {
    const r = await harness.run({ ...paths(), machine, cycles: "fixed 50000", timeoutMs: 90000, finalShot: true, keys: SETTLE });
    const shot = r.shots[0];
    assert.ok(r.lines.length === 1 && r.lines[0] === "RAYCASTR needs a VGA (mode 13h).", `${machine}: message ${JSON.stringify(r.lines)}`);
    assert.ok(r.errorlevel > 0, `${machine}: errorlevel ${r.errorlevel} non-zero`);
    assert.ok(r.shellContinued, `${machine}: the shell ran the next command`);
    const sizes = new Set(r.frameSizes.map(([w, h]) => `${w}x${h}`));
    assert.ok(sizes.size <= 1, `${machine}: the screen never changed size: ${[...sizes]} (final ${shot.width}x${shot.height})`);
    const lit = litShare(shot);
    assert.ok(lit > 0.02, `${machine}: banner still on screen (${(lit * 100).toFixed(1)} % lit)`);
  });
});

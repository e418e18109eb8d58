// novga.js -- DOSBox-X as a CGA or Hercules machine: RAYCASTR says it needs
// a VGA, exits non-zero and leaves the text screen as it was: the screen
// never changes size and the emulator's banner at the top is still there,
// which any mode set would have cleared.
"use strict";
const { harness, paths, test } = require("./common");

// Share of lit pixels in the top 40 % of the screen (the banner's text).
function litShare({ data, width, height }) {
  let lit = 0;
  const n = Math.floor(height * 0.4) * width;
  for (let p = 0; p < n; p++) if (data[p * 4] | data[p * 4 + 1] | data[p * 4 + 2]) lit++;
  return lit / n;
}

test("novga", async (check) => {
  for (const machine of ["cga", "hercules"]) {
    const r = await harness.run({ ...paths(), machine, cycles: "fixed 50000", timeoutMs: 30000, finalShot: true });
    const shot = r.shots[0];
    check(r.lines.length === 1 && r.lines[0] === "RAYCASTR needs a VGA (mode 13h).", `${machine}: message ${JSON.stringify(r.lines)}`);
    check(r.errorlevel > 0, `${machine}: errorlevel ${r.errorlevel} non-zero`);
    check(r.shellContinued, `${machine}: the shell ran the next command`);
    const sizes = new Set(r.frameSizes.map(([w, h]) => `${w}x${h}`));
    check(sizes.size <= 1, `${machine}: the screen never changed size: ${[...sizes]} (final ${shot.width}x${shot.height})`);
    const lit = litShare(shot);
    check(lit > 0.02, `${machine}: banner still on screen (${(lit * 100).toFixed(1)} % lit)`);
  }
});

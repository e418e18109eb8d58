// walk.js -- DOSBox-X: held arrow keys reach the int 9 handler and move the
// view in the demo maze, one phase per run, each checked from the ESC
// report's position:
//   forward  from (224,288) facing east down the north corridor: x grows, y stays
//   turn     LEFT turns toward north (the angle decreases through 0)
//   blocked  facing the corridor's west end wall, 96 units away: stops short
//            of it (the seed's 48-unit HitTest distance) and stays on its row
//   slide    into that wall at 160 degrees: slides south down the side
//            corridor instead of stopping
// After each phase the screen (before ESC) equals raycastr-host's render of
// the reported POV pixel for pixel, the face box aside (it animates), and ESC
// leaves text mode and errorlevel 0.  Movement is by the time (the PIT), so the
// cycles setting changes only how fast the scene loads.
// ctest: timeout 210
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const fs = require("fs");
const os = require("os");
const path = require("path");
const { execFileSync } = require("child_process");
const { harness, paths, checkReport, positionLine, DRAWN } = require("./common");
const { screenOf, inBox } = require("../../tools/harness/lib/screen");
const { diffImage } = require("../../tools/harness/lib/diffpage");

const { geometry } = require("../../tools/harness/lib/layout");

const ROOT = path.join(__dirname, "../..");

function hostScreen(exe, pos) {
  const out = path.join(fs.mkdtempSync(path.join(os.tmpdir(), "walk-")), "W.PCX");
  execFileSync(path.join(path.dirname(path.resolve(exe)), "raycastr-host"),
    ["data/DEMO.SCN", `/POV:${pos.x},${pos.y},${pos.deg}`, `/SHOT:${out}`], { cwd: ROOT });
  return screenOf(harness.decodePcx(fs.readFileSync(out)));
}

async function phase(name, pov, keys) {
  const r = await harness.run({
    ...paths(), args: `/POV:${pov}`, cycles: "fixed 20000", timeoutMs: 90000, finalShot: true,
    keys: [DRAWN, ...keys, { waitFaces: 1, why: "a frame after the key's release: the view at rest" }, { shot: "end" },
      { tap: "ESC" }],
  });
  checkReport(r.lines);
  const m = /^Position: (\d+) (\d+) (\d+\.\d\d)$/.exec(positionLine(r.lines));
  assert.ok(m !== null, `${name}: position line ${JSON.stringify(positionLine(r.lines))}`);
  assert.ok(r.errorlevel === 0 && r.shellContinued && r.shots.at(-1).width === 720,
    `${name}: errorlevel ${r.errorlevel}, the shell went on, text mode`);
  const pos = { x: +m[1], y: +m[2], deg: +m[3] };
  const want = hostScreen(paths().exe, pos), got = r.shots[0];
  const { pixels } = diffImage(want, got, undefined, inBox(want.width, 2, geometry(paths().exe).face));
  assert.equal(pixels, 0, `${name}: the screen equals the host render of ${m.slice(1).join(" ")} (${pixels} pixels differ)`);
  return pos;
}

// A key is held until N face frames passed (the face steps every 9 timer
// ticks, the game's clock; the first step may come a tick after the
// press): the distances asked for are three ticks (30 units), enough to
// show the direction, and the walls are reached in fewer ticks than held.
test("walk", async (t) => {
  await t.test("forward", async () => {
    const fwd = await phase("forward", "224,288,0", [{ hold: "UP", faces: 2, why: "9 ticks or more: 90 units" }]);
    assert.ok(fwd.x >= 224 + 30 && fwd.y === 288 && fwd.deg === 0, `forward: east along the view to ${fwd.x},${fwd.y}`);
  });
  await t.test("turn", async () => {
    const turn = await phase("turn", "224,288,0", [{ hold: "LEFT", faces: 1, why: "1 to 9 ticks: less than 90 degrees" }]);
    assert.ok(turn.deg > 270 && turn.deg < 360 && turn.x === 224, `turn: left, toward north, to ${turn.deg} degrees`);
  });
  await t.test("blocked", async () => {
    const stop = await phase("blocked", "224,288,180", [{ hold: "UP", faces: 3, why: "18 ticks: the wall is 5 away" }]);
    assert.ok(stop.x >= 128 + 38 && stop.x <= 128 + 58 && stop.y === 288, `blocked: stopped at x ${stop.x}, 38..58 from the wall`);
  });
  await t.test("slide", async () => {
    const slide = await phase("slide", "224,288,160", [{ hold: "UP", faces: 5, why: "36 ticks into the wall" }]);
    assert.ok(slide.y >= 288 + 30 && slide.x < 224, `slide: along the wall, south to ${slide.x},${slide.y}`);
  });
});

// controls.js -- DOSBox-X: the controls of the genre, each played on
// RAYCASTR.EXE with /RECORD and /LOG, the recording then played by
// raycastr-host /PLAY: the host's log of every frame's POV must equal the
// DOS one byte for byte (one movement rule, the same bits), and so must the
// report's position.  Then each control must show in the log and recording:
//   strafe  Alt+RIGHT from (1216,640), a hall, facing east: south, the angle kept;
//           then "," (strafe left): back north
//   run     Shift+UP: 20 units a tick where UP alone walks 10, each frame
//           by its own time (dt, 1/256 tick)
//   mouse   the mouse moved right (int 33h): the view turns right, no key held
//   pause   Pause, the mouse moved while paused, SPACE: the view did not
//           turn; the report's "Paused" line, and Ticks as the recorded
//           frames' ticks (the pause left out)
//   edge    HARD.SCN from (3900,2590) east to the open map edge, LEFT, UP:
//           slides north along the edge instead of stopping
//   map     Tab at demo_corner's POV: the screen is the golden
//           map_demo_corner.pcx (raycastr-host /MAP:) pixel for pixel, the
//           face box aside (it animates); Tab again: the 3-D view,
//           demo_corner.pcx
// A key is held until the view changed a number of times (frames that
// moved), so the tests ask for directions and ratios, never for distances.
// ctest: timeout 400
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const fs = require("fs");
const os = require("os");
const path = require("path");
const { execFileSync } = require("child_process");
const { harness, paths, checkReport, DRAWN, RUNNING } = require("./common");
const { screenOf, inBox } = require("../../tools/harness/lib/screen");
const { diffImage } = require("../../tools/harness/lib/diffpage");

const GOLDEN = path.join(__dirname, "../golden");
const FACE = { x: 266, y: 133, w: 50, h: 45 };

const IN = { UP: 1, DOWN: 2, LEFT: 4, RIGHT: 8, STRAFE_L: 16, STRAFE_R: 32, RUN: 64 };

// "RCR3": 4 + 16 header bytes, then held, dt (u16, 1/256 tick), presses,
// turn (i16) a frame.
function frames(rec) {
  assert.equal(rec.subarray(0, 4).toString("latin1"), "RCR3", "the recording's format");
  const out = [];
  for (let o = 20; o + 6 <= rec.length; o += 6)
    out.push({ held: rec[o], dt: rec.readUInt16LE(o + 1), presses: rec[o + 3], turn: rec.readInt16LE(o + 4) });
  return out;
}

// A frame moved `units` world units a tick for its dt: the log's whole
// units differ from the exact motion by less than one, and the step's
// rounding (1/65536 unit).
const speed = (f, d, units) => Math.abs(d - (units * f.dt) / 256) < 1 + 1 / 65536;

function logLines(buf) {
  return buf.toString("latin1").trim().split("\n").map((l) => {
    const [frame, x, y, deg] = l.trim().split(" ");
    return { frame: +frame, x: +x, y: +y, deg: +deg };
  });
}

function position(lines) {
  const line = lines.find((l) => l.startsWith("Position:"));
  assert.ok(line && /^Position: \d+ \d+ \d+\.\d\d$/.test(line), `position line ${JSON.stringify(line)}`);
  return line;
}

function hostReplay(exe, scene, rec) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "controls-"));
  fs.writeFileSync(path.join(dir, "R.RCR"), rec);
  const data = path.join(path.dirname(path.resolve(exe)), "data", scene);
  const out = execFileSync(path.join(path.dirname(path.resolve(exe)), "raycastr-host"),
    [data, "/PLAY:R.RCR", "/LOG:H.LOG"], { cwd: dir }).toString();
  return { log: fs.readFileSync(path.join(dir, "H.LOG")), lines: out.split("\n") };
}

// One run: the keys, then ESC; the DOS log against the host's replay.
async function play(name, scene, pov, keys) {
  const r = await harness.run({
    ...paths(), args: `DATA\\${scene} /POV:${pov} /RECORD:R.RCR /LOG:L.LOG`, cycles: "fixed 20000",
    timeoutMs: 90000, readFiles: ["R.RCR", "L.LOG"],
    keys: [DRAWN, RUNNING, ...keys, { tap: "ESC" }],
  });
  checkReport(r.lines);
  assert.equal(r.errorlevel, 0, `${name}: errorlevel`);
  const host = hostReplay(paths().exe, scene, r.files["R.RCR"]);
  assert.ok(r.files["L.LOG"].equals(host.log), `${name}: raycastr-host /PLAY's log equals RAYCASTR.EXE's`);
  assert.equal(position(host.lines), position(r.lines), `${name}: the same final position`);
  return { frames: frames(r.files["R.RCR"]), log: logLines(r.files["L.LOG"]), lines: r.lines };
}

// Frame i's movement: log[i] - log[i - 1] (the start before frame 0).
function steps(run, start) {
  return run.log.map((p, i) => {
    const before = i ? run.log[i - 1] : start;
    return { ...run.frames[i], dx: p.x - before.x, dy: p.y - before.y, deg: p.deg };
  });
}

// A picture after the one that changed: the screen holds a whole frame.
const STEADY = { waitFaces: 1, why: "a later frame, the change drawn whole" };

test("controls", async (t) => {
  await t.test("strafe", async () => {
    const run = await play("strafe", "DEMO.SCN", "1216,640,0", [
      { press: "LALT" }, { hold: "RIGHT", views: 6, why: "Alt+RIGHT strafed" }, { release: "LALT" },
      { hold: ",", views: 4, why: ", strafed" }]);
    const s = steps(run, { x: 1216, y: 640 });
    const right = s.filter((f) => f.held === IN.STRAFE_R), left = s.filter((f) => f.held === IN.STRAFE_L);
    assert.ok(right.some((f) => f.dt) && left.some((f) => f.dt), "Alt+RIGHT and , were recorded as strafes");
    assert.ok(s.every((f) => f.deg === 0 && f.dx === 0), "the angle and x kept");
    assert.ok(right.every((f) => speed(f, f.dy, 10)), "Alt+RIGHT: south 10 a tick");
    assert.ok(left.every((f) => speed(f, f.dy, -10)), ", : north 10 a tick");
  });
  await t.test("run", async () => {
    const run = await play("run", "DEMO.SCN", "224,288,0", [
      { hold: "UP", views: 4, why: "UP walked" }, { press: "LSHIFT" }, { hold: "UP", views: 4, why: "Shift+UP ran" },
      { release: "LSHIFT" }]);
    const s = steps(run, { x: 224, y: 288 });
    const walk = s.filter((f) => f.held === IN.UP), fast = s.filter((f) => f.held === (IN.UP | IN.RUN));
    assert.ok(walk.some((f) => f.dt) && fast.some((f) => f.dt), "UP and Shift+UP were recorded");
    assert.ok(walk.every((f) => speed(f, f.dx, 10)), "UP: 10 units a tick");
    assert.ok(fast.every((f) => speed(f, f.dx, 20)), "Shift+UP: 20 units a tick");
  });
  await t.test("mouse", async () => {
    const run = await play("mouse", "DEMO.SCN", "224,288,0", [{ mouse: [60, 0] },
      { waitViews: 1, why: "the mouse turned the view" }, { mouse: [60, 0] }, { waitViews: 1, why: "it turned again" }]);
    const turned = run.frames.reduce((a, f) => a + f.turn, 0);
    assert.ok(turned > 0, `the mouse's motion was recorded as a right turn (${turned} units)`);
    assert.ok(run.frames.every((f) => f.held === 0), "no key held");
    assert.equal(run.log.at(-1).deg, (turned % 1440) / 4, "the view turned by the recorded units");
  });
  await t.test("pause", async () => {
    // Host time: a paused program draws nothing and the emulator shows no
    // clock of its own (tools/harness/lib/picture.js), so nothing can be
    // waited for until the key that ends the pause.
    const run = await play("pause", "DEMO.SCN", "224,288,0", [
      { tap: "PAUSE" }, { wait: 300 }, { mouse: [80, 0] }, { wait: 1500 }, { tap: "SPACE" }]);
    assert.ok(run.log.every((p) => p.deg === 0), "the mouse moved while paused: no turn");
    const m = /^Paused: (\d+) ticks, not in Ticks$/.exec(run.lines.find((l) => l.startsWith("Paused")) ?? "");
    assert.ok(m && +m[1] >= 5, `the report's Paused line: ${m && m[0]}`);
    const ticks = +/^ Ticks: (\d+)$/.exec(run.lines[4])[1];
    const recorded = run.frames.reduce((a, f) => a + f.dt, 0) / 256;
    assert.ok(Math.abs(ticks - recorded) <= 3, `Ticks ${ticks} = the frames' ${recorded.toFixed(2)}, the pause's ${m[1]} left out`);
  });
  await t.test("edge", async () => {
    const run = await play("edge", "HARD.SCN", "3900,2590,0", [
      { hold: "UP", faces: 4, why: "27 ticks or more: 186 units to the edge and stopped there" },
      { hold: "LEFT", views: 10, why: "LEFT turned toward north" },
      { hold: "UP", faces: 3, why: "18 ticks or more sliding along the edge" }]);
    const atEdge = run.log.findIndex((p) => p.deg !== 0);
    assert.ok(atEdge > 0 && run.log[atEdge - 1].x >= 4086, `east to the edge: x ${run.log[atEdge - 1]?.x}`);
    const end = run.log.at(-1);
    assert.ok(end.deg > 270 && end.deg < 360, `turned north-east: ${end.deg}`);
    assert.ok(end.y < 2590 - 20 && end.x >= 4086 && end.x < 4096, `slid north along the edge to ${end.x},${end.y}`);
  });
  await t.test("map", async () => {
    const r = await harness.run({
      ...paths(), args: "/POV:1088,768,45", cycles: "fixed 20000", timeoutMs: 90000,
      keys: [DRAWN, { tap: "TAB" }, { waitViews: 1, why: "Tab showed the map" }, STEADY, { shot: "map" },
        { tap: "TAB" }, { waitViews: 1, why: "Tab showed the view" }, STEADY, { shot: "view" }, { tap: "ESC" }],
    });
    checkReport(r.lines);
    for (const [shot, name] of [[r.shots[0], "map_demo_corner"], [r.shots[1], "demo_corner"]]) {
      const want = screenOf(harness.decodePcx(fs.readFileSync(path.join(GOLDEN, `${name}.pcx`))));
      const { pixels } = diffImage(want, shot, undefined, inBox(want.width, 2, FACE));
      assert.equal(pixels, 0, `the screen after Tab equals ${name}.pcx (${pixels} pixels differ)`);
    }
  });
});

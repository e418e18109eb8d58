// motion.js -- DOSBox-X at the shipped speed (cycles=fixed 3000, about 38
// f/s): the view moves at the frame rate, not at the timer's 18.2 Hz.  UP
// held (east down the demo maze's first corridor), then RIGHT, with /RECORD and /LOG; the recording played by
// raycastr-host /PLAY /LOG /DUMP:1 gives the same log byte for byte (each
// frame moved by its recorded dt, 1/256 tick), and then:
//   - every frame with a key held and a turn's or a step's time (dt) shows
//     a POV other than the frame before's, and the host's picture of it
//     differs from the one before: no frame in play repeats a picture;
//   - those frames outnumber the timer ticks they took by half again (they
//     would be at most one a tick if the view moved once a tick);
//   - the recorded times add up to the report's Ticks within a tick or two.
// Keys are held until the view changed a number of times (frames that
// moved); the test asks for per-frame facts and ratios of emulated time.
// ctest: timeout 300
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const fs = require("fs");
const os = require("os");
const path = require("path");
const { execFileSync } = require("child_process");
const { harness, paths, checkReport, parseReport, DRAWN, RUNNING } = require("./common");

const IN = { UP: 1, RIGHT: 8 };
const TICK = 256; // ticks24_8 (src/game/move.h)

// "RCR3": 4 + 16 header bytes, then held, dt (u16), presses, turn (i16) a frame.
function frames(rec) {
  assert.equal(rec.subarray(0, 4).toString("latin1"), "RCR3", "the recording's format");
  const out = [];
  for (let o = 20; o + 6 <= rec.length; o += 6) out.push({ held: rec[o], dt: rec.readUInt16LE(o + 1) });
  return out;
}

// raycastr-host /PLAY of the recording: its log and every frame's picture.
function hostReplay(exe, rec, count) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "motion-"));
  try {
    fs.writeFileSync(path.join(dir, "R.RCR"), rec);
    const bin = path.dirname(path.resolve(exe));
    execFileSync(path.join(bin, "raycastr-host"), [path.join(bin, "data", "DEMO.SCN"), "/PLAY:R.RCR", "/LOG:H.LOG", "/DUMP:1"],
      { cwd: dir });
    const dump = (n) => fs.readFileSync(path.join(dir, `D${String(n).padStart(7, "0")}.PCX`));
    return { log: fs.readFileSync(path.join(dir, "H.LOG")), pictures: Array.from({ length: count }, (_, i) => dump(i + 1)) };
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
}

test("the view moves every frame in play", async () => {
  const r = await harness.run({
    ...paths(), args: "DATA\\DEMO.SCN /RECORD:R.RCR /LOG:L.LOG", cycles: "fixed 3000",
    timeoutMs: 120000, readFiles: ["R.RCR", "L.LOG"],
    keys: [DRAWN, RUNNING, { hold: "UP", views: 40, why: "UP moved the view" },
      { hold: "RIGHT", views: 60, why: "RIGHT turned the view" }, { tap: "ESC" }],
  });
  checkReport(r.lines);
  assert.equal(r.errorlevel, 0, "errorlevel");
  const rec = frames(r.files["R.RCR"]);
  const log = r.files["L.LOG"].toString("latin1").trim().split("\n").map((l) => l.trim());
  assert.equal(log.length, rec.length, "a log line a recorded frame");
  const host = hostReplay(paths().exe, r.files["R.RCR"], rec.length);
  assert.ok(r.files["L.LOG"].equals(host.log), "raycastr-host /PLAY's log equals RAYCASTR.EXE's");

  // A turn of at least one engine unit needs 13/256 tick, a step of a whole
  // world unit 26/256: frames shorter than that may keep the integer POV.
  const moving = rec.map((f, i) => i > 0 && ((f.held === IN.RIGHT && f.dt >= 13) || (f.held === IN.UP && f.dt >= 26)));
  const held = rec.map((f, i) => i).filter((i) => moving[i]);
  assert.ok(held.some((i) => rec[i].held === IN.RIGHT) && held.some((i) => rec[i].held === IN.UP),
    "RIGHT and UP were recorded");
  const sameLog = held.filter((i) => log[i].split(" ").slice(1).join(" ") === log[i - 1].split(" ").slice(1).join(" "));
  assert.deepEqual(sameLog, [], `frames whose POV equals the frame before's (of ${held.length} moving)`);
  const samePicture = held.filter((i) => host.pictures[i].equals(host.pictures[i - 1]));
  assert.deepEqual(samePicture, [], `frames whose picture equals the one before (of ${held.length} moving)`);

  const ticks = held.reduce((a, i) => a + rec[i].dt, 0) / TICK;
  const report = parseReport(r.lines);
  console.log(`${held.length} frames with a key held in ${ticks.toFixed(2)} ticks (${(held.length / ticks).toFixed(2)} a tick); ` +
    `the report: ${report.frames} frames, ${report.ticks} ticks, ${report.fps} f/s`);
  assert.ok(held.length >= 1.5 * ticks, `${held.length} changed pictures >= 1.5 x the ${ticks.toFixed(2)} ticks they took`);
  const recorded = rec.reduce((a, f) => a + f.dt, 0) / TICK;
  assert.ok(Math.abs(recorded - report.ticks) <= 2, `the frames' time ${recorded.toFixed(2)} ticks = the report's ${report.ticks}`);
});

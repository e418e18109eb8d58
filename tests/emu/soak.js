// soak.js -- long runs: ten game minutes of seeded random input played back
// (/PLAY of a generated recording: 10920 timer ticks, every movement key
// combination, held and tapped, + and -), then seeded random live key
// presses and holds through the int 9 handler, keys the program knows and
// keys it does not.  Neither hangs or crashes; the /LOG of every frame never
// has the POV inside a wall or off the map; the reports are complete and
// the free memory at the end equals that at the start.
// ctest: timeout 400
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const fs = require("fs");
const path = require("path");
const { harness, paths, checkReport, DRAWN } = require("./common");

const TICKS = 10920;                       // 10 minutes at 18.2065 Hz

function rng(seed) {                       // xorshift32: the same run every time
  let s = seed >>> 0;
  return (n) => { s ^= s << 13; s >>>= 0; s ^= s >>> 17; s ^= s << 5; s >>>= 0; return s % n; };
}

function cells(dataDir) {
  const lines = fs.readFileSync(path.join(dataDir, "DEMO.SCN"), "latin1").split(/\r?\n/);
  const map = lines.slice(lines.findIndex((l) => /^map\s*$/i.test(l)) + 1, undefined).slice(0, 64);
  return (x, y) => !/[. ]/.test(map[y >> 6][x >> 6]);
}

function recording() {
  const r = rng(1995), frames = [];
  for (let t = 0; t < TICKS;) {
    const held = r(16), run = 1 + r(40);
    for (let i = 0; i < run && t < TICKS; i++) {
      const ticks = 1 + r(3);
      frames.push(held, ticks, r(50) === 0 ? 1 + r(2) : 0);    // now and then + or -
      t += ticks;
    }
  }
  const head = Buffer.alloc(20);
  head.write("RCRD", 0, "latin1");
  [224 << 16, 288 << 16, 0, 10000].forEach((v, i) => head.writeUInt32LE(v >>> 0, 4 + 4 * i));
  return Buffer.concat([head, Buffer.from(frames)]);
}

function checkLog(label, log, solid) {
  const rows = log.toString("latin1").trim().split("\n").map((l) => l.split(" ").map(Number));
  const bad = rows.filter(([, x, y]) => x < 0 || y < 0 || x >= 4096 || y >= 4096 || solid(x, y));
  assert.ok(rows.length > 0 && bad.length === 0, `${label}: ${rows.length} logged POVs, ${bad.length} inside a wall or off the map`);
  return rows;
}

function checkMemory(label, lines) {
  // Found by name: the report's lines after Memory move as it gains some.
  const find = (re) => lines.map((l) => re.exec(l)).find(Boolean);
  const start = find(/^Memory: (\d+)k$/), end = find(/^Memory at end: (\d+)k$/);
  assert.ok(start && end && start[1] === end[1], `${label}: memory at start ${start?.[1]}k = at end ${end?.[1]}k`);
}

const LIVE_KEYS = ["UP", "DOWN", "LEFT", "RIGHT", "EQUAL", "MINUS", "SPACE", "ENTER", "A", "Q", "Z", 340, 342, 258];

function liveScript() {
  // The holds and pauses are host time on purpose: random, and whatever
  // the program made of them is checked through /RECORD and the host's
  // replay, never from the script.
  const r = rng(64), steps = [DRAWN];
  for (let i = 0; i < 120; i++) {
    const key = LIVE_KEYS[r(LIVE_KEYS.length)];
    steps.push(r(3) ? { hold: key, ms: 20 + r(400) } : { press: key }, { wait: r(80) });
    if (!("hold" in steps.at(-2))) steps.push({ release: steps.at(-2).press });
  }
  return [...steps, { tap: "ESC" }];
}

test("soak", async (t) => {
  const { data } = paths();
  const solid = cells(data);
  await t.test("playback", async () => {
    const played = await harness.run({
      ...paths(), args: "/PLAY:SOAK.RCR /LOG:SOAK.LOG", cycles: "fixed 50000", timeoutMs: 300000,
      files: [{ path: "SOAK.RCR", contents: recording() }], readFiles: ["SOAK.LOG"], finalShot: true,
    });
    const frames = (recording().length - 20) / 3;
    checkReport(played.lines, { frames });
    assert.ok(played.errorlevel === 0 && played.shellContinued, `playback: errorlevel ${played.errorlevel}, shell went on`);
    assert.ok(played.shots.at(-1).width === 720, "playback: text mode at the end");
    const rows = checkLog("playback", played.files["SOAK.LOG"], solid);
    assert.equal(rows.length, frames, `playback: a POV logged for each of the ${frames} frames`);
    checkMemory("playback", played.lines);
  });

  await t.test("live keys", async () => {
    const live = await harness.run({
      ...paths(), args: "/LOG:LIVE.LOG", cycles: "fixed 20000", timeoutMs: 120000, keys: liveScript(),
      readFiles: ["LIVE.LOG"], finalShot: true,
    });
    checkReport(live.lines);
    assert.ok(live.errorlevel === 0 && live.shellContinued, `live keys: errorlevel ${live.errorlevel}, shell went on`);
    assert.ok(live.shots.at(-1).width === 720, "live keys: text mode at the end");
    checkLog("live keys", live.files["LIVE.LOG"], solid);
    checkMemory("live keys", live.lines);
  });
});

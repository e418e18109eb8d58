// test_walk.js -- the whole-walk figures (tools/cyclemodel/walk.js) on
// made-up frame times: the sample, the statistics, the present rules.
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const path = require("path");
const w = require(path.join(__dirname, "../../tools/cyclemodel/walk"));

test("the walk's length is BENCH_PATH's", () => {
  const n = w.walkLength(path.join(__dirname, "../.."));
  assert.ok(n > 600 && n < 1000, `walk of ${n} frames`);
});

test("the sample covers the walk evenly, k <= 5", () => {
  assert.deepEqual(w.sampleOf(678, 5), { skip: 1, every: 5, frames: 136, last: 676, walk: 678 });
  assert.equal(w.sampleOf(678, 1).frames, 677); // the last frame has no render_frame after it
  assert.throws(() => w.sampleOf(678, 6), /every k-th frame/);
  assert.throws(() => w.sampleOf(678, 0), /every k-th frame/);
});

test("statistics of the frame times", () => {
  const frames = [10, 20, 20, 30, 50].map((ms) => ({ ms, presentMs: 2 }));
  const s = w.walkStats(frames);
  assert.equal(s.frames, 5);
  assert.equal(s.fps, 1000 * 5 / 130);
  assert.equal(s.median, 20);
  assert.equal(s.worst, 50);
  assert.equal(s.p95, 50);
  assert.equal(s.over1, 4 / 5); // over 14.27 ms
  assert.equal(s.over2, 2 / 5); // over 28.54 ms
});

test("the retrace wait quantises, the race does not", () => {
  // 15 ms frames miss one refresh by a little: waiting for the retrace
  // shows each for two refreshes; racing the beam waits at most a part of one.
  const frames = Array.from({ length: 300 }, (_, i) => ({ ms: 15 + (i % 7) * 0.1, presentMs: 4 }));
  const s = w.walkStats(frames);
  assert.ok(Math.abs(s.shown.retrace - w.REFRESH_HZ / 2) < 0.2, `retrace wait ${s.shown.retrace}`);
  assert.ok(s.shown.race > 0.9 * s.shown.none, `race ${s.shown.race}, no wait ${s.shown.none}`);
  assert.ok(s.shown.none <= w.REFRESH_HZ + 0.5, "never more than a frame a refresh");
});

test("the race never starts before the frame is drawn, nor waits a refresh", () => {
  for (let t = 0; t < 3 * w.SLOT_MS; t += 0.37)
    for (const p of [1, 4, 7.8, 12]) {
      const s = w.raceStart(t, p);
      assert.ok(s >= t && s - t < w.SLOT_MS, `start ${s} for t ${t}, present ${p}`);
    }
});

// walk.js -- the whole /BENCH walk on the modelled machines: which frames
// are traced, per-frame figures, and what the player is shown.
//
// A figure of the walk is read from every frame or from an even sample of
// it (every k-th frame, k <= 5), never from a few windows: the walk's
// stretches differ by half (docs/performance.md).
"use strict";
const fs = require("fs");
const path = require("path");
const { execFileSync } = require("child_process");

// Mode 13h's refresh: the 25.175 MHz dot clock over 800 dots a line and 449
// lines a frame (VGA 320x200 is 640x400 double-scanned), 70.086 Hz.
const REFRESH_HZ = 25175000 / (800 * 449);
const SLOT_MS = 1000 / REFRESH_HZ;
// Of the 449 lines, 400 are shown: 200 rows of mode 13h, each twice, the
// first 37 lines after the vertical retrace begins (src/render/present.h).
const LINES = 449, ROW_LINES = 2, FIRST_LINE = 449 - 412;
const VIEW_Y = 40, VIEW_H = 120;   // src/base/config.h, the game's view
const beamAt = (row) => ((FIRST_LINE + ROW_LINES * row) * SLOT_MS) / LINES;

// The race (beam_wait, src/render/present.cpp) for a present taking
// `presentMs`, seen as one sweep down the view's rows (the traces hold each
// frame's present time, not its rows): the earliest start at or after t at
// which no refresh begins inside the span of (write time - beam time) over
// the rows, with the program's margin.
function raceStart(t, presentMs) {
  const a = -beamAt(VIEW_Y), z = presentMs - beamAt(VIEW_Y + VIEW_H);
  const margin = SLOT_MS / 128 + presentMs / 16;
  const lo = Math.min(a, z) - margin, width = Math.abs(z - a) + 2 * margin;
  if (width >= SLOT_MS) return Math.ceil(t / SLOT_MS - 1e-9) * SLOT_MS;
  const x = (((t + lo) % SLOT_MS) + SLOT_MS) % SLOT_MS;
  return x < SLOT_MS - width ? t : t + SLOT_MS - x;
}

// The walk's loop frames, from src/game/replay.cpp's BENCH_PATH (the legs'
// frame counts), so that the tool follows the program.
function walkLength(root) {
  const src = fs.readFileSync(path.join(root, "src/game/replay.cpp"), "utf8");
  const body = src.match(/BENCH_PATH\[\] = \{([\s\S]*?)\n\};/);
  if (!body) throw new Error("no BENCH_PATH in src/game/replay.cpp");
  const legs = [...body[1].matchAll(/\{[A-Z_| ]+, *(\d+)\}/g)].map((m) => Number(m[1]));
  if (!legs.length) throw new Error("BENCH_PATH has no legs");
  return legs.reduce((a, b) => a + b, 0);
}

// Loop frames 1..n are the walk (render_frame call 0 is the start-up's
// frame); a traced frame ends at the next render_frame, so the last
// frame that can be traced is n - 1.  Every k-th from 1.
function sampleOf(n, every) {
  if (!(every >= 1 && every <= 5)) throw new Error(`--every ${every}: the walk is sampled every k-th frame, 1 <= k <= 5`);
  return { skip: 1, every, frames: Math.floor((n - 2) / every) + 1, last: 1 + every * Math.floor((n - 2) / every), walk: n };
}

const quantile = (sorted, q) => sorted[Math.min(sorted.length - 1, Math.ceil(q * sorted.length) - 1)];

// The present rules the player can be shown frames under, each a function
// from the frame's render and present ms and the time now (ms, 0 at a
// retrace's start) to the time the present starts.
const RULES = {
  // Every frame as soon as it is drawn (/BENCH): torn when the beam meets it.
  none: (t) => t,
  // The wait for the start of a vertical retrace (3DAh bit 3) before the
  // blit: a frame that misses a refresh waits for the next whole one.
  retrace: (t) => Math.ceil(t / SLOT_MS - 1e-9) * SLOT_MS,
  // Racing the beam (Play, /PLAY and /BENCH /VSYNC): a frame waits only
  // while its copy would cross the beam.
  race: (t, f) => raceStart(t, f.presentMs),
};

// Shown f/s under a rule: the frames in the walk's order, each drawn
// (`ms - presentMs`), then presented when the rule lets it start, the next
// frame drawn after that; a frame is shown when its present ends in a
// refresh of its own (as the program counts them: Beam.shown), so never
// more than one a refresh.
function shown(frames, rule) {
  let t = 0, n = 0, last = -1;
  for (const f of frames) {
    t = rule(t + f.ms - f.presentMs, f) + f.presentMs;
    const refresh = Math.floor(t / SLOT_MS);
    if (refresh !== last) n++;
    last = refresh;
  }
  return (1000 * n) / t;
}

// frames: [{ms, presentMs}] on one machine.
function walkStats(frames, rules = RULES) {
  const ms = frames.map((f) => f.ms).sort((a, b) => a - b);
  const total = ms.reduce((a, b) => a + b, 0);
  const over = (k) => frames.filter((f) => f.ms > k * SLOT_MS).length / frames.length;
  return {
    frames: frames.length, fps: (1000 * frames.length) / total, median: quantile(ms, 0.5), p95: quantile(ms, 0.95),
    worst: ms[ms.length - 1], over1: over(1), over2: over(2),
    shown: Object.fromEntries(Object.entries(rules).map(([k, r]) => [k, shown(frames, r)])),
  };
}

// ms per frame along the walk, one line per machine (`series`: name ->
// [[frame, ms]]), as an SVG by gnuplot; the refresh slots drawn across.
function plot(series, { title, out }) {
  const dir = fs.mkdtempSync(path.join(require("os").tmpdir(), "walkplot-"));
  try {
    const names = Object.keys(series);
    names.forEach((n, i) => fs.writeFileSync(path.join(dir, `${i}.dat`), series[n].map(([x, y]) => `${x} ${y.toFixed(3)}`).join("\n") + "\n"));
    const script = [
      `set terminal svg size 900,420 dynamic font "sans,11"`,
      `set output '${out}'`,
      `set title "${title}"`,
      `set xlabel "frame of the /BENCH walk"`,
      `set ylabel "ms per frame"`,
      `set key outside right top`,
      `set grid ytics`,
      `set yrange [0:*]`,
      ...[1, 2, 3].map((k) => `set arrow from graph 0, first ${(k * SLOT_MS).toFixed(2)} to graph 1, first ${(k * SLOT_MS).toFixed(2)} nohead dt 2 lc rgb "#999999"`),
      `plot ` + names.map((n, i) => `'${dir}/${i}.dat' using 1:2 with lines lw 1.5 title "${n}"`).join(", "),
    ].join("\n");
    execFileSync("gnuplot", [], { input: script });
  } finally { fs.rmSync(dir, { recursive: true, force: true }); }
}

module.exports = { REFRESH_HZ, SLOT_MS, LINES, ROW_LINES, raceStart, walkLength, sampleOf, walkStats, shown, RULES, plot };

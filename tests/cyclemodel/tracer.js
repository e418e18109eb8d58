// tracer.js -- the dosbox-debug tracer end to end (label emu): one /BENCH
// frame traced through the named pipe must be a whole frame with every stage
// in it -- the compiled scalers in walls, the blit's rep movsd into A000h in
// present.  Counts, not times, and exact where the frame fixes them: the
// demo maze is closed, so each of the view's VIEW_W columns (layout.json)
// draws its slice with one far call into a compiled scaler
// (asm/draw.asm: call far [es:...], the frame's only far calls through ES);
// exactly one frame mark.  Exit 77 (skipped) without dosbox-debug/tmux.
//   node tracer.js RAYCASTR.EXE DATA_DIR RAYCASTR.EXE.map
"use strict";
const assert = require("node:assert/strict");
const path = require("path");
const { trace, haveDosboxDebug } = require(path.join(__dirname, "../../tools/cyclemodel/trace"));
const { readMapFile } = require(path.join(__dirname, "../../tools/cyclemodel/aggregate"));
const { geometry } = require(path.join(__dirname, "../../tools/harness/lib/layout"));

const [exe, data, mapFile] = process.argv.slice(2);
if (!haveDosboxDebug()) { console.log("dosbox-debug or tmux missing: skipped"); process.exit(77); }
(async () => {
  const map = readMapFile(mapFile);
  const agg = await trace({ exe, data, args: "/BENCH", map, mode: "frames", skip: 2, frames: 1, timeoutMs: 120000 });
  const s = agg.summary(agg.marks);
  console.log(`frame 3: ${s.instructions} instructions`, s.stageInstructions);
  assert.equal(agg.marks, 1);
  assert.equal(agg.frameList.length, 1, `one frame, whole: ${agg.frameList.map((f) => f.instructions)} instructions`);
  for (const st of ["cast", "walls", "present", "other"]) assert.ok(s.stageInstructions[st] > 0, `${st} has instructions`);
  assert.ok(s.routines.some((r) => r.name.startsWith("compiled scalers") && r.stage === "walls"), "scalers counted in walls");
  const blit = s.forms.find((f) => /^movsd .*rep/.test(f.form));
  assert.ok(blit && blit.count >= 1, "the blit's rep movsd was traced");
  const columns = geometry(exe).view.w, count = (form) => s.forms.find((f) => f.form === form)?.count ?? 0;
  assert.equal(count("call m 16 es:"), columns, `one far call into a compiled scaler per column (${columns})`);
  assert.deepEqual(s.unknown, {}, "every form priced");
  // Sampled (the whole walk's mode): frames 2, 4 and 6 whole, and frame 2
  // as the same frame traced alone above gives it, but for where the
  // debugger delivers an interrupt pending at its stop: after render_frame's
  // push, which the sampled log starts after, or before the frame's first
  // instruction, where the window starts (an ISR is about 30 instructions).
  const sampled = await trace({ exe, data, args: "/BENCH", map, mode: "sample", skip: 2, every: 2, frames: 3, timeoutMs: 120000 });
  assert.deepEqual(sampled.frameList.map((f) => f.index), [2, 4, 6], "the sampled frames are 2, 4, 6");
  const apart = sampled.frameList[0].instructions - (agg.frameList[0].instructions - 1);
  assert.ok(Math.abs(apart) <= 64, `frame 2 sampled = frame 2 alone, an interrupt aside: ${apart} instructions apart`);
  for (const f of sampled.frameList) assert.ok(f.instructions > 10000, `sampled frame ${f.index} whole: ${f.instructions} instructions`);
  console.log("tracer: passed");
})().catch((e) => { console.error(e.stack || e.message); process.exit(1); });

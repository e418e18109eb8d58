// reserve.js -- too little DOS memory at every edge the allocations have:
// /RESERVE:kb swept over the values where the clipped scalers' segment, the
// compiled scalers' segments (two for RC320160.EXE, one for RAYCASTR.EXE)
// and then the tables, textures and frame stop fitting.  The edges move
// with the EXE's size, so the sweep walks them from the report's Memory
// (the largest free block once everything is allocated): after a run at
// kb that reports m, the next allocation to fail is the one that took that
// block, near kb + m + 1; the sweep runs around it (up to 25 KB past it:
// RC320160.EXE hung there when only its first scaler segment fitted) and
// goes on from there until RAYCASTR refuses.  Each run must end by itself:
// errorlevel 0 with the report or 8 with the memory message, text mode
// back and the machine state as found (probe.js); the sweep must see both.
// node reserve.js RAYCASTR.EXE RC320160.EXE DATA_DIR
// ctest: timeout 900 args EXE RC320160 DATA
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const path = require("path");
const { withProbe, checkProbe } = require("./probe");
const { attack } = require("./observed");
const { SETTLE } = require("./common");

const [RAYCASTR, RC320160, DATA] = process.argv.slice(2);
const MEMORY = /^RAYCASTR: memory: not enough free memory/;
const memoryOf = (lines) => Number(/^Memory: (\d+)k$/.exec(lines.find((l) => l.startsWith("Memory:")) ?? "")?.[1] ?? -1);

const once = (exe, kb) => attack(`${path.basename(exe)} /RESERVE:${kb}`, `/RESERVE:${kb} /FRAMES:3`, async (run) => {
  const label = `${path.basename(exe)} /RESERVE:${kb}`;
  const r = await run(withProbe({ exe, data: DATA, args: `/RESERVE:${kb} /FRAMES:3`, cycles: "fixed 50000",
    timeoutMs: 90000, finalShot: true, keys: SETTLE })).catch((e) => assert.fail(`${label}: no end (${e.message.split("\n")[0]})`));
  checkProbe((ok, msg) => assert.ok(ok, msg), label, r);
  if (r.errorlevel === 0)   // the report (its Memory may be near 0k here)
    assert.ok(r.lines[0] === "Raycasting Performance" && r.lines.includes("Frames: 3"),
      `${label}: the report of 3 frames: ${JSON.stringify(r.lines)}`);
  else
    assert.ok(r.errorlevel === 8 && r.lines.length === 1 && MEMORY.test(r.lines[0]),
      `${label}: errorlevel ${r.errorlevel} (0 or 8), ${JSON.stringify(r.lines)}`);
  assert.ok(r.shellContinued && r.shots.at(-1).width === 720, `${label}: the shell went on in text mode`);
  return { level: r.errorlevel, memory: memoryOf(r.lines) };
});

test("reserve", async (t) => {
  for (const exe of [RAYCASTR, RC320160])
    await t.test(path.basename(exe), async (st) => {
      const seen = new Map();   // kb -> { level, memory }
      const at = (kb) => st.test(`/RESERVE:${kb}`, async () => seen.set(kb, await once(exe, kb)));
      let kb = 1;
      await at(kb);
      for (let edge = 0; edge < 6 && seen.get(kb)?.level === 0 && seen.get(kb).memory >= 0; ++edge) {
        const next = kb + seen.get(kb).memory + 1;
        for (const d of [-1, 0, 1, 3, 12, 25]) if (!seen.has(next + d)) await at(next + d);
        kb = next + 1;
      }
      const levels = new Set([...seen.values()].map((v) => v.level));
      assert.ok(levels.has(0) && levels.has(8), `the sweep crossed the edges: ${JSON.stringify([...seen])}`);
    });
});

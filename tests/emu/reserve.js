// reserve.js -- too little DOS memory at every edge the allocations have:
// /RESERVE:kb swept over the values where the compiled scalers' segments
// (two for RC320160.EXE, one for RAYCASTR.EXE), then the clipped scalers'
// segment, then the tables, textures and frame stop fitting.  Each run must
// end by itself: errorlevel 0 with the report (the C++ drawer takes over
// when the scalers do not fit) or 8 with the memory message, text mode
// back and the machine state as found (probe.js).
// node reserve.js RAYCASTR.EXE RC320160.EXE DATA_DIR
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const path = require("path");
const { harness } = require("./common");
const { withProbe, checkProbe } = require("./probe");

const [RAYCASTR, RC320160, DATA] = process.argv.slice(2);
// Seen in DOSBox-X (docs/reliability.md): RAYCASTR.EXE draws with every
// scaler up to 304, with the C++ drawer from 306, refuses from 370;
// RC320160.EXE up to 240, the C++ drawer from 242 (its second scaler
// segment no longer fits), refuses from 338.
const SWEEPS = [
  { exe: RAYCASTR, kb: [300, 304, 305, 306, 310, 360, 366, 370, 380] },
  { exe: RC320160, kb: [236, 240, 241, 242, 250, 258, 265, 334, 336, 338, 346] },
];
const MEMORY = /^RAYCASTR: memory: not enough free memory/;

async function once(exe, kb) {
  const label = `${path.basename(exe)} /RESERVE:${kb}`;
  const r = await harness.run(withProbe({ exe, data: DATA, args: `/RESERVE:${kb} /FRAMES:3`, cycles: "fixed 50000",
    timeoutMs: 30000, finalShot: true })).catch((e) => assert.fail(`${label}: no end (${e.message.split("\n")[0]})`));
  checkProbe((ok, msg) => assert.ok(ok, msg), label, r);
  if (r.errorlevel === 0)   // the report (its Memory may be near 0k here)
    assert.ok(r.lines[0] === "Raycasting Performance" && r.lines.includes("Frames: 3"),
      `${label}: the report of 3 frames: ${JSON.stringify(r.lines)}`);
  else
    assert.ok(r.errorlevel === 8 && r.lines.length === 1 && MEMORY.test(r.lines[0]),
      `${label}: errorlevel ${r.errorlevel} (0 or 8), ${JSON.stringify(r.lines)}`);
  assert.ok(r.shellContinued && r.shots.at(-1).width === 720, `${label}: the shell went on in text mode`);
  return r.errorlevel;
}

test("reserve", async (t) => {
  for (const { exe, kb } of SWEEPS)
    await t.test(path.basename(exe), async (st) => {
      const seen = new Set();
      for (const k of kb) await st.test(`/RESERVE:${k}`, async () => seen.add(await once(exe, k)));
      assert.ok(seen.has(0) && seen.has(8), `the sweep crossed the edge: errorlevels ${[...seen]}`);
    });
});

// tearing.js -- no torn frames: a burst of screenshots of RAYCASTR.EXE at
// 3000 cycles while it turns on the spot (the present races the beam).  Every frame it
// draws is in its /LOG; raycastr-host renders each logged POV, and every
// screenshot's 240x120 view must equal one of them whole.  A screenshot
// whose top half is one frame and bottom half another would match none.
//   node tearing.js RAYCASTR.EXE DATA_DIR   (raycastr-host beside the EXE)
// ctest: timeout 360
"use strict";
const fs = require("fs");
const os = require("os");
const path = require("path");
const { execFileSync } = require("child_process");
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { harness, paths, DRAWN } = require("./common");
const { screenOf } = require("../../tools/harness/lib/screen");
const { geometry } = require("../../tools/harness/lib/layout");

const VIEW = geometry(paths().exe).view;          // the game view's place on the screen
const SHOTS = 200;

// The view rectangle of an RGBA screen at 640x400, as one string.
function viewOf(shot) {
  const rows = [];
  for (let y = VIEW.y * 2; y < (VIEW.y + VIEW.h) * 2; y += 2) {
    const o = (y * shot.width + VIEW.x * 2) * 4;
    rows.push(Buffer.from(shot.data.subarray(o, o + VIEW.w * 2 * 4)).toString("latin1"));
  }
  return rows;
}

test("tearing", async () => {
  const check = (ok, msg) => assert.ok(ok, msg);
  const { exe, data } = paths();
  const host = path.join(path.dirname(path.resolve(exe)), "raycastr-host");
  // Each new picture the emulator shows (a refresh of its VGA that
  // changed), copied as it came: every one a screen as it was displayed.
  const burst = Array.from({ length: SHOTS }, (_, i) => ({ picture: `s${i}`, why: "the next picture while turning" }));
  const r = await harness.run({ exe, data, args: "/LOG:POV.TXT", cycles: "fixed 3000", timeoutMs: 200000,
    readFiles: ["POV.TXT"],
    keys: [DRAWN, { press: "RIGHT" }, { waitViews: 1, why: "RIGHT turned the view" }, ...burst,
      { release: "RIGHT" }, { tap: "ESC" }] });
  check(r.errorlevel === 0, `errorlevel ${r.errorlevel}`);
  check(r.lines.includes("Retrace: waited"), "the report says every present waited for the beam");
  const povs = new Set(["224,288,0.00"]);   // DEMO.SCN's start: the first frame
  for (const line of r.files["POV.TXT"].toString("latin1").split(/\r?\n/).filter(Boolean)) {
    const [, x, y, deg] = line.split(" ");
    povs.add(`${x},${y},${deg}`);
  }
  check(povs.size > 10, `the log holds ${povs.size} POVs while turning`);

  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "tearing-"));
  const top = new Map(), bottom = new Map(), whole = new Set(), frames = new Map();
  let i = 0;
  for (const pov of povs) {
    const out = path.join(dir, `f${i++}.pcx`);
    execFileSync(host, [path.join(data, "DEMO.SCN"), `/POV:${pov}`, `/SHOT:${out}`]);
    const rows = viewOf(screenOf(harness.decodePcx(fs.readFileSync(out))));
    whole.add(rows.join(""));
    frames.set(pov, rows);
    top.set(rows.slice(0, VIEW.h / 2).join(""), pov);
    bottom.set(rows.slice(VIEW.h / 2).join(""), pov);
  }
  let torn = 0, distinct = new Set();
  for (const s of r.shots) {
    const rows = viewOf(s), key = rows.join("");
    distinct.add(key);
    if (whole.has(key)) continue;
    const t = top.get(rows.slice(0, VIEW.h / 2).join("")), b = bottom.get(rows.slice(VIEW.h / 2).join(""));
    ++torn;
    // Where it tears: the first view row that differs from the frame its top is.
    const first = t ? frames.get(t).findIndex((row, y) => row !== rows[y]) : -1;
    const colours = new Set(rows.join("").match(/[\s\S]{4}/g)).size;
    console.log(`shot ${s.name}: not one frame (top from ${t ?? "none"}, bottom from ${b ?? "none"}; torn at view row ${first}; ${colours} colours)`);
  }
  check(distinct.size > 5, `the burst saw ${distinct.size} different frames (it was turning)`);
  check(torn === 0, `${torn} of ${r.shots.length} screenshots hold two frames`);
  fs.rmSync(dir, { recursive: true, force: true });
});

// viewsizes.js -- the benchmark-only builds RC16080.EXE (160x80) and
// RC320160.EXE (320x160) next to RAYCASTR.EXE, so docs/performance.md's
// view-size rows compare like with like.  For each, with its assembly
// routines and with the C++ ones (/C):
//   - the /VIEW cast results equal raycastr-host's (the 240-column game
//     build, an independent program): one table step a column in every
//     build, so column j of a W-wide view is the host's column
//     j + (240 - W) / 2 -- all 160 of RC16080's, the middle 240 of
//     RC320160's;
//   - the frame shows that view: in the view rectangle (layout.json) every
//     column has at least two colours and the rectangle many, so a blank
//     frame fails;
//   - the asm frame equals the C++ one byte for byte.
// ctest: timeout 120
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const fs = require("fs");
const os = require("os");
const path = require("path");
const { execFileSync } = require("child_process");
const { harness, paths } = require("./common");
const { geometry } = require("../../tools/harness/lib/layout");

const ROOT = path.resolve(__dirname, "../..");
const POV = "1088,768,45";

async function shot(exe, extra) {
  const r = await harness.run({ exe, data: paths().data, args: `/POV:${POV} /SHOT:S.PCX /VIEW:S.TXT ${extra}`,
    cycles: "fixed 50000", timeoutMs: 90000, readFiles: ["S.PCX", "S.TXT"] });
  return { level: r.errorlevel, pcx: r.files["S.PCX"], view: columns(r.files["S.TXT"].toString()) };
}

// "column angle style texcol distance" lines -> [column, "the rest"].
function columns(text) {
  return text.split("\n").filter((l) => /^\d+ /.test(l)).map((l) => { const [c, ...rest] = l.split(" "); return [+c, rest.join(" ")]; });
}

function hostView() {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "viewsizes-"));
  const host = path.join(path.dirname(path.resolve(paths().exe)), "raycastr-host");
  execFileSync(host, ["data/DEMO.SCN", `/POV:${POV}`, `/VIEW:${path.join(dir, "H.TXT")}`], { cwd: ROOT });
  return columns(fs.readFileSync(path.join(dir, "H.TXT"), "utf8"));
}

function checkFrame(name, pcx, view) {
  const img = harness.decodePcx(pcx), all = new Set();
  const flat = [];
  for (let x = view.x; x < view.x + view.w; x++) {
    const seen = new Set();
    for (let y = view.y; y < view.y + view.h; y++) seen.add(img.indices[y * img.width + x]);
    if (seen.size < 2) flat.push(x - view.x);
    for (const c of seen) all.add(c);
  }
  assert.ok(flat.length === 0 && all.size >= 16, `${name}: the frame shows the view (${all.size} colours; one-colour columns: ${flat.slice(0, 10).join(" ") || "none"})`);
}

test("viewsizes", async (t) => {
  const host = hostView();
  assert.equal(host.length, geometry(paths().exe).view.w, "raycastr-host's /VIEW has a line a column of the game view");
  for (const name of ["RC16080.EXE", "RC320160.EXE"]) await t.test(name, async () => {
    const exe = path.join(path.dirname(path.resolve(paths().exe)), name);
    const { view } = geometry(exe), off = (host.length - view.w) / 2;
    const asm = await shot(exe, ""), cpp = await shot(exe, "/C");
    assert.ok(asm.level === 0 && cpp.level === 0, `${name}: errorlevels ${asm.level}, ${cpp.level}`);
    for (const [label, got] of [["asm", asm], ["/C", cpp]]) {
      assert.equal(got.view.length, view.w, `${name} ${label}: /VIEW has ${view.w} columns`);
      const shared = got.view.filter(([c]) => c + off >= 0 && c + off < host.length);
      const differ = shared.filter(([c, rest]) => rest !== host[c + off][1]).map(([c]) => c);
      assert.ok(shared.length === Math.min(view.w, host.length) && differ.length === 0,
        `${name} ${label}: ${shared.length} columns equal raycastr-host's columns ${off > 0 ? "+" : ""}${off}${differ.length ? `; differ: ${differ.slice(0, 10).join(" ")}` : ""}`);
      checkFrame(`${name} ${label}`, got.pcx, view);
    }
    assert.ok(asm.pcx.equals(cpp.pcx), `${name}: the asm frame equals the C++ one`);
  });
});

#!/usr/bin/env node
// golden -- the golden-frame check.  For every POV in tests/golden/povs.txt
// (a line ending in "map": its overhead map, /MAP: instead of /SHOT:):
//   host    render with raycastr-host, compare with tests/golden/<name>.pcx/.txt:
//           a change detector (the goldens are raycastr-host renders, see update),
//           it fails on any change to a frame, not only on a wrong one
//   dos     render with RAYCASTR.EXE in an emulator (--emulator dosbox-x|dosbox074,
//           --extra "/C" for more switches), compare with the same files
//   update  re-render the goldens with raycastr-host and list what changed
// A mismatch writes expected / actual / difference PNGs and an HTML page side
// by side under --out (default build/golden-diff) and prints the page's path.
"use strict";
const fs = require("fs");
const path = require("path");
const { execFileSync } = require("child_process");
const harness = require("../lib");
const { goldenArgs, OPTIONS } = require("../lib/goldenargs");
const { writeDiffPage } = require("../lib/diffpage");

const ROOT = path.resolve(__dirname, "../../..");
const GOLDEN = path.join(ROOT, "tests/golden");
const USAGE = `usage: node tools/harness/bin/golden.js host|dos|update [options]
  host    raycastr-host's frames against tests/golden (a change detector)
  dos     RAYCASTR.EXE's frames in an emulator against the same files
  update  re-render tests/golden with raycastr-host, list what changed
${OPTIONS} (default build/golden-diff)`;

function povs() {
  return fs.readFileSync(path.join(GOLDEN, "povs.txt"), "utf8").split("\n")
    .filter((l) => l.trim() && !l.startsWith("#"))
    .map((l) => {
      const [name, scene, x, y, deg, kind] = l.trim().split(/\s+/);
      return { name, scene, x, y, deg, frame: kind === "map" ? "/MAP:" : "/SHOT:" };
    });
}

function renderHost(host, p, dir) {
  const out = path.join(dir, p.name);
  execFileSync(host, [`data/${p.scene}`, `/POV:${p.x},${p.y},${p.deg}`, `${p.frame}${out}.pcx`, `/VIEW:${out}.txt`],
    { cwd: ROOT, stdio: ["ignore", "pipe", "inherit"] });
  return { pcx: fs.readFileSync(`${out}.pcx`), txt: fs.readFileSync(`${out}.txt`) };
}

async function renderDos(o, p) {
  const r = await harness.run({
    exe: o.exe, data: o.data, emulator: o.emulator, cycles: "fixed 50000", timeoutMs: 60000,
    args: `DATA\\${p.scene} /POV:${p.x},${p.y},${p.deg} ${p.frame}S.PCX /VIEW:S.TXT ${o.extra}`,
    readFiles: ["S.PCX", "S.TXT"],
  });
  if (r.errorlevel !== 0) throw new Error(`${p.name}: errorlevel ${r.errorlevel}: ${r.lines.join(" / ")}`);
  return { pcx: r.files["S.PCX"], txt: r.files["S.TXT"] };
}

// The diff page compares palette indices: two indices of one colour still differ.
function report(outDir, name, expected, actual) {
  const e = harness.decodePcx(expected), a = harness.decodePcx(actual);
  return writeDiffPage(outDir, name, e, a, { same: (i) => e.indices[i] === a.indices[i] }).page;
}

function compare(o, p, got) {
  const want = { pcx: fs.readFileSync(path.join(GOLDEN, `${p.name}.pcx`)), txt: fs.readFileSync(path.join(GOLDEN, `${p.name}.txt`)) };
  const bad = [];
  if (!want.pcx.equals(got.pcx)) bad.push(`frame differs: see ${report(o.out, p.name, want.pcx, got.pcx)}`);
  if (!want.txt.equals(got.txt)) bad.push("/VIEW text differs");
  console.log(`${bad.length ? "FAIL" : "ok  "} ${p.name}${bad.length ? ": " + bad.join("; ") : ""}`);
  return bad.length === 0;
}

function update(o) {
  const tmp = fs.mkdtempSync(path.join(require("os").tmpdir(), "golden-"));
  for (const p of povs()) {
    const got = renderHost(o.host, p, tmp);
    const file = (ext) => path.join(GOLDEN, `${p.name}.${ext}`);
    const changed = !fs.existsSync(file("pcx")) || !fs.readFileSync(file("pcx")).equals(got.pcx) ||
      !fs.readFileSync(file("txt")).equals(got.txt);
    fs.writeFileSync(file("pcx"), got.pcx);
    fs.writeFileSync(file("txt"), got.txt);
    fs.writeFileSync(file("png"), harness.pcxToPng(got.pcx));
    console.log(`${changed ? "CHANGED  " : "unchanged"} ${p.name}`);
  }
}

async function main() {
  const { mode, o } = goldenArgs(ROOT, "golden-diff", USAGE);
  const t0 = Date.now();
  if (mode === "update") return update(o);
  let ok = true;
  if (mode === "host") {
    const tmp = fs.mkdtempSync(path.join(require("os").tmpdir(), "golden-"));
    for (const p of povs()) ok = compare(o, p, renderHost(o.host, p, tmp)) && ok;
  } else {
    const list = povs();
    const worker = async () => { for (let p; (p = list.shift());) ok = compare(o, p, await renderDos(o, p)) && ok; };
    await Promise.all([worker(), worker()]);                  // two emulators at a time
  }
  const what = mode === "host" ? "host (change detector: the frames equal the committed goldens)" : mode;
  console.log(`golden ${what} ${o.emulator === "dosbox-x" || mode === "host" ? "" : o.emulator + " "}${o.extra}: ${ok ? "passed" : "FAILED"} in ${((Date.now() - t0) / 1000).toFixed(1)} s wall`);
  process.exitCode = ok ? 0 : 1;
}

main().catch((e) => { console.error(e.message); process.exitCode = 1; });

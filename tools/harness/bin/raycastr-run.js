#!/usr/bin/env node
// raycastr-run -- runs RAYCASTR.EXE once in an emulator and prints its output
// and errorlevel.  Files it writes can be fetched (PCX converted to PNG).
"use strict";
const fs = require("fs");
const path = require("path");
const harness = require("../lib");
const cli = require("../lib/cli");

const USAGE = `usage: node tools/harness/bin/raycastr-run.js --exe RAYCASTR.EXE [--data DIR] [--args "/FRAMES:30"]
  [--emulator dosbox-x|dosbox074] [--cputype 386] [--cycles "fixed 3000"]
  [--keys script.json | --keys '[{"waitDrawn":true},{"waitFaces":2},{"tap":"ESC"}]']
  [--shot final.png] [--get NAME[=HOSTFILE]]... [--timeout SECONDS] [--quiet]
Key script steps (tools/harness/lib/keys.js, docs/harness.md): press/release/
tap/hold (+views/faces/shows/ms)/waitFor/waitFile/waitVideo/waitDrawn/
waitViews/waitFaces/waitFrames/wait/shot/mouse; a shot step's name is the PNG
file it is saved to.  --get SHOT.PCX=out.png
converts a PCX to PNG.  Exits 0 when the run completed (whatever errorlevel).`;

function options() {
  const { values } = cli.parse(USAGE, {
    options: {
      exe: { type: "string" }, data: { type: "string" }, args: { type: "string", default: "" },
      emulator: { type: "string", default: "dosbox-x" }, cputype: { type: "string", default: "386" },
      cycles: { type: "string", default: "fixed 3000" }, keys: { type: "string" },
      shot: { type: "string" }, get: { type: "string", multiple: true, default: [] },
      timeout: { type: "string", default: "60" }, quiet: { type: "boolean", default: false },
    },
  });
  if (!values.exe) cli.fail(USAGE, "--exe is required");
  return values;
}

function keyScript(arg) {
  if (!arg) return [];
  return JSON.parse(arg.trim().startsWith("[") ? arg : fs.readFileSync(arg, "utf8"));
}

function saveFile(name, buf, dest) {
  const out = dest || name;
  const isPcxToPng = /\.png$/i.test(out) && /\.pcx$/i.test(name);
  fs.writeFileSync(out, isPcxToPng ? harness.pcxToPng(buf) : buf);
  console.log(`saved ${name} -> ${out}`);
}

function savePng(shot, file) {
  const out = /\.png$/i.test(file) ? file : `${file}.png`;
  fs.mkdirSync(path.dirname(path.resolve(out)), { recursive: true });
  fs.writeFileSync(out, harness.encodePng(shot));
  console.log(`screenshot ${shot.width}x${shot.height} -> ${out}`);
}

async function main() {
  const o = options();
  const gets = o.get.map((g) => g.split("="));
  const result = await harness.run({
    exe: o.exe, data: o.data, args: o.args, emulator: o.emulator, cputype: o.cputype,
    cycles: o.cycles, keys: keyScript(o.keys), timeoutMs: Number(o.timeout) * 1000,
    readFiles: gets.map(([name]) => name), finalShot: Boolean(o.shot),
  });
  if (!o.quiet) for (const line of [result.title, ...result.lines].filter((l) => l !== null)) console.log(line);
  for (const shot of result.shots) savePng(shot, shot.name === "final" ? o.shot : shot.name);
  for (const [name, dest] of gets) saveFile(name, result.files[name], dest);
  console.log(`errorlevel: ${result.errorlevel}`);
  console.log(`(${result.emulator}, ${(result.wallMs / 1000).toFixed(1)} s wall)`);
}

main().then(() => process.exit(0), (e) => { console.error(`raycastr-run: ${e.message}`); process.exit(2); });

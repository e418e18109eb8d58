#!/usr/bin/env node
// emulators -- the same RAYCASTR.EXE in DOSBox-X and DOSBox 0.74, side by
// side: /BENCH, /BENCH /VSYNC and play from the start (/FRAMES:N, which
// waits for the retrace as play does), each at cputype=386 and the same
// fixed cycles; a table of the report's Memory, Frames, Ticks and f/s.
// docs/harness.md quotes it.
"use strict";
const path = require("path");
const harness = require("../lib");
const cli = require("../lib/cli");

const ROOT = path.resolve(__dirname, "../../..");
const USAGE = `usage: node tools/harness/bin/emulators.js [--exe build/RAYCASTR.EXE] [--data build/data]
       [--cycles 3000] [--frames 300]
Runs /BENCH, /BENCH /VSYNC and /FRAMES:N (play from the start) in DOSBox-X and
DOSBox 0.74 at cputype=386, fixed cycles, and prints the reports side by side.`;
const { values: o } = cli.parse(USAGE, { options: {
  exe: { type: "string", default: path.join(ROOT, "build/RAYCASTR.EXE") },
  data: { type: "string", default: path.join(ROOT, "build/data") },
  cycles: { type: "string", default: "3000" }, frames: { type: "string", default: "300" } } });
if (!/^\d+$/.test(o.cycles) || !/^\d+$/.test(o.frames)) cli.fail(USAGE, "--cycles and --frames take counts");

const RUNS = [["/BENCH", "/BENCH"], ["/BENCH /VSYNC", "/BENCH /VSYNC"], [`play, /FRAMES:${o.frames}`, `/FRAMES:${o.frames}`]];
const EMULATORS = ["dosbox-x", "dosbox074"];

async function report(emulator, args) {
  const r = await harness.run({ exe: o.exe, data: o.data, emulator, args, cycles: `fixed ${o.cycles}`, timeoutMs: 900000 });
  const get = (re) => r.lines.map((l) => re.exec(l)).find(Boolean)?.[1] ?? "?";
  if (r.errorlevel !== 0) throw new Error(`${emulator} ${args}: errorlevel ${r.errorlevel}: ${r.lines.join(" / ")}`);
  return { memory: get(/^Memory: (\d+k)$/), frames: get(/^Frames: (\d+)$/), ticks: get(/^ Ticks: (\d+)$/), fps: get(/^Frame rate: +([\d.]+) f\/s$/) };
}

(async () => {
  const jobs = RUNS.flatMap(([label, args]) => EMULATORS.map((e) => ({ label, args, e })));
  const out = [];
  for (let i = 0; i < jobs.length; i += 2)                    // two emulators at a time
    out.push(...await Promise.all(jobs.slice(i, i + 2).map((j) => report(j.e, j.args))));
  console.log(`| run (cycles fixed ${o.cycles}) | DOSBox-X f/s | DOSBox 0.74 f/s | 0.74 / X | frames, ticks X / 0.74 | Memory X / 0.74 |`);
  console.log("|---|---|---|---|---|---|");
  RUNS.forEach(([label], i) => {
    const [x, d] = [out[2 * i], out[2 * i + 1]];
    console.log(`| ${label} | ${x.fps} | ${d.fps} | ${(d.fps / x.fps).toFixed(3)} | ${x.frames}, ${x.ticks} / ${d.frames}, ${d.ticks} | ${x.memory} / ${d.memory} |`);
  });
})().catch((e) => { console.error(`emulators: ${e.message}`); process.exit(1); });

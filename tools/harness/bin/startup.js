#!/usr/bin/env node
// startup -- RAYCASTR.EXE's start-up: from the program's start (game_main
// opens the timer) to its first full frame on the screen, the report's
// Start-up line, at fixed cycles (emulated time: the same on every run).
//   node tools/harness/bin/startup.js [--exe build/RAYCASTR.EXE] [--data build/data] [--cycles 3000]
"use strict";
const path = require("path");
const harness = require("../lib");
const cli = require("../lib/cli");

const ROOT = path.resolve(__dirname, "../../..");
const USAGE = `usage: node tools/harness/bin/startup.js [--exe build/RAYCASTR.EXE] [--data build/data] [--cycles 3000]
The report's Start-up line of /FRAMES:0 and FIG1.SCN /FRAMES:0 in DOSBox-X and
DOSBox 0.74 at fixed cycles.`;
const { values: o } = cli.parse(USAGE, { options: {
  exe: { type: "string", default: path.join(ROOT, "build/RAYCASTR.EXE") },
  data: { type: "string", default: path.join(ROOT, "build/data") },
  cycles: { type: "string", default: "3000" } } });

(async () => {
  for (const emulator of ["dosbox-x", "dosbox074"]) {
    for (const args of ["/FRAMES:0", "data\\FIG1.SCN /FRAMES:0"]) {
      const r = await harness.run({ exe: o.exe, data: o.data, emulator, args, cycles: `fixed ${o.cycles}`, timeoutMs: 120000 });
      const line = r.lines.find((l) => l.startsWith("Start-up:")) ?? `no Start-up line: ${r.lines.join(" / ")}`;
      console.log(`${emulator.padEnd(9)} cycles ${o.cycles}  ${args.padEnd(24)} ${line}`);
    }
  }
})().catch((e) => { console.error(`startup: ${e.message}`); process.exit(2); });

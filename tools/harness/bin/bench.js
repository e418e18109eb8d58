#!/usr/bin/env node
// bench -- the performance runs behind docs/performance.md.  In DOSBox-X at
// cputype=386 and fixed cycles (emulated time then follows the instructions
// executed, so the program's own f/s report is a reproducible benchmark):
//   /BENCH and /BENCH /C at 3000, 6000 and 12000 cycles, each run twice;
//   a corridor-facing and a wall-facing frame loop (view distance);
//   /BENCH on the benchmark-only view sizes RC16080.EXE and RC320160.EXE;
//   BLITTEST.EXE at 3000 cycles.
// Writes the tables to --out (default docs/performance.md); --cyclemodel then
// also regenerates the real-hardware section (tools/cyclemodel/report.js).
"use strict";
const fs = require("fs");
const path = require("path");
const harness = require("../lib");
const cli = require("../lib/cli");

const ROOT = path.resolve(__dirname, "../../..");
const STAGES = ["Cast", "Fill", "Walls", "Present"];
const USAGE = `usage: node tools/harness/bin/bench.js [--exe build/RAYCASTR.EXE] [--blittest build/BLITTEST.EXE]
       [--data build/data] [--out docs/performance.md] [--cyclemodel]
The /BENCH, view-distance, view-size and BLITTEST runs in DOSBox-X (cputype=386,
fixed cycles), written between the generated markers of --out (about 10 min);
--cyclemodel then also runs tools/cyclemodel/report.js for the same file.`;

function parseReport(lines) {
  const num = (re) => { const m = lines.map((l) => re.exec(l)).find(Boolean); return m ? Number(m[1]) : null; };
  const stages = Object.fromEntries(STAGES.map((s) => [s, num(new RegExp(`^ *${s}: +([\\d.]+) ms/frame`))]));
  return { fps: num(/^Frame rate: +([\d.]+) f\/s/), frames: num(/^Frames: (\d+)/), ticks: num(/^ Ticks: (\d+)/), stages };
}

async function raycastr(o, args, cycles) {
  const r = await harness.run({ exe: o.exe, data: o.data, args, cycles: `fixed ${cycles}`, timeoutMs: 600000 });
  if (r.errorlevel !== 0) throw new Error(`${args} at ${cycles}: errorlevel ${r.errorlevel}: ${r.lines.join(" / ")}`);
  return parseReport(r.lines);
}

// Runs the jobs two at a time (two cores); results in job order.
async function pool(jobs) {
  const out = new Array(jobs.length);
  let next = 0;
  const worker = async () => { for (let i; (i = next++) < jobs.length;) out[i] = await jobs[i](); };
  await Promise.all([worker(), worker()]);
  return out;
}

const pct = (x, total) => `${Math.round((100 * x) / total)} %`;

function benchTable(rows) {
  const lines = ["| cycles | path | run 1 f/s | run 2 f/s | cast | fill | walls | present |", "|---|---|---|---|---|---|---|---|"];
  for (const { cycles, path: p, runs } of rows) {
    const s = runs[0].stages, total = STAGES.reduce((a, k) => a + s[k], 0);
    lines.push(`| ${cycles} | ${p} | ${runs[0].fps.toFixed(2)} | ${runs[1].fps.toFixed(2)} | ` +
      STAGES.map((k) => `${s[k].toFixed(2)} ms (${pct(s[k], total)})`).join(" | ") + " |");
  }
  return lines.join("\n");
}

function ratioTable(rows) {
  const lines = ["| cycles | asm f/s | C++ f/s | asm / C++ |", "|---|---|---|---|"];
  for (const c of [...new Set(rows.map((r) => r.cycles))]) {
    const asm = rows.find((r) => r.cycles === c && r.path === "asm").runs[0].fps;
    const cpp = rows.find((r) => r.cycles === c && r.path === "C++ (/C)").runs[0].fps;
    lines.push(`| ${c} | ${asm.toFixed(2)} | ${cpp.toFixed(2)} | ${(asm / cpp).toFixed(2)} |`);
  }
  return lines.join("\n");
}

async function blittest(o) {
  const r = await harness.run({ exe: o.blittest, data: o.data, cycles: "fixed 3000", timeoutMs: 120000 });
  if (r.errorlevel !== 0) throw new Error(`BLITTEST: errorlevel ${r.errorlevel}`);
  return r.lines.map((l) => `    ${l}`).join("\n");
}

async function main() {
  const { values: o } = cli.parse(USAGE, {
    options: {
      exe: { type: "string", default: path.join(ROOT, "build/RAYCASTR.EXE") },
      blittest: { type: "string", default: path.join(ROOT, "build/BLITTEST.EXE") },
      data: { type: "string", default: path.join(ROOT, "build/data") },
      out: { type: "string", default: path.join(ROOT, "docs/performance.md") },
      cyclemodel: { type: "boolean", default: false },
    },
  });
  const t0 = Date.now();
  const plan = [];
  for (const cycles of [3000, 6000, 12000])
    for (const [name, extra] of [["asm", ""], ["C++ (/C)", " /C"]]) plan.push({ cycles, path: name, args: `/BENCH${extra}` });
  const jobs = plan.flatMap((p) => [() => raycastr(o, p.args, p.cycles), () => raycastr(o, p.args, p.cycles)]);
  const views = [["corridor (start, 60 cells ahead)", "/POV:224,288,0"], ["wall (96 units ahead)", "/POV:224,288,180"]];
  for (const [, pov] of views) for (const extra of ["", " /C"]) jobs.push(() => raycastr(o, `${pov} /FRAMES:200${extra}`, 3000));
  const sizes = [["160x80", "RC16080.EXE"], ["320x160", "RC320160.EXE"]];
  for (const [, exe] of sizes)
    for (const extra of ["", " /C"])
      jobs.push(() => raycastr({ ...o, exe: path.join(path.dirname(o.exe), exe) }, `/BENCH${extra}`, 3000));
  const results = await pool(jobs);
  const rows = plan.map((p, i) => ({ ...p, runs: [results[2 * i], results[2 * i + 1]] }));
  const dist = results.slice(plan.length * 2, plan.length * 2 + 4);
  const size = results.slice(plan.length * 2 + 4);
  const main3000 = (p) => rows.find((r) => r.cycles === 3000 && r.path === p).runs[0];
  const sizeRows = [["240x120", main3000("asm"), main3000("C++ (/C)")],
    ...sizes.map(([v], i) => [v, size[2 * i], size[2 * i + 1]])];
  const sizeTable = ["| view | pixels | asm f/s | cast | walls | C++ f/s |", "|---|---|---|---|---|---|",
    ...sizeRows.map(([v, a, c]) => { const [w, h] = v.split("x").map(Number);
      return `| ${v} | ${w * h} | ${a.fps.toFixed(2)} | ${a.stages.Cast.toFixed(2)} ms | ${a.stages.Walls.toFixed(2)} ms | ${c.fps.toFixed(2)} |`; })].join("\n");
  const blit = await blittest(o);
  const distTable = ["| view | asm f/s | C++ f/s |", "|---|---|---|",
    ...views.map(([name], i) => `| ${name} | ${dist[2 * i].fps.toFixed(2)} | ${dist[2 * i + 1].fps.toFixed(2)} |`)].join("\n");
  const doc = fs.readFileSync(o.out, "utf8");
  const generated = `<!-- generated by: node tools/harness/bin/bench.js -->
Measured ${new Date().toISOString().slice(0, 10)} with \`node tools/harness/bin/bench.js\` (DOSBox-X 8.4.2 wasm,
cputype=386, \`cycles=fixed N\`; ${((Date.now() - t0) / 1000).toFixed(0)} s wall).

### /BENCH: frames/s and where a frame's time goes

Stage times are the program's own PIT measurements (ms per frame, share of
the four stages), from run 1.

${benchTable(rows)}

### asm against C++

${ratioTable(rows)}

### View distance (fixed POV, 200 frames, cycles 3000)

${distTable}

### View size (/BENCH, cycles 3000)

One table step (1/4 degree) per column, so the narrow view sees 40 degrees
and the wide one 80; the 240x120 row is the game's, from the table above.

${sizeTable}

### BLITTEST.EXE (cycles 3000)

${blit}
<!-- end generated -->`;
  const marked = /<!-- generated by: node tools\/harness\/bin\/bench.js -->[\s\S]*<!-- end generated -->/;
  fs.writeFileSync(o.out, marked.test(doc) ? doc.replace(marked, generated) : `${doc}\n${generated}\n`);
  console.log(generated);
  if (o.cyclemodel) {
    const status = await cli.run(process.execPath, [path.join(ROOT, "tools/cyclemodel/report.js"),
      "--exe", o.exe, "--data", o.data, "--out", o.out], { stdio: "inherit" });
    if (status !== 0) throw new Error("tools/cyclemodel/report.js failed");
  }
}

main().catch((e) => { console.error(e.message); process.exitCode = 1; });

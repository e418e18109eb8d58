#!/usr/bin/env node
// report.js -- regenerates docs/accuracy.md and docs/accuracy/*.png:
//   1. build/tools/accuracy/accuracy data  (errors against the exact grid intersection)
//   2. RAYCASTR.EXE /BENCH /FRAMES:N /P:name and /P:name /C in DOSBox-X at
//      cycles=fixed 3000, per variant; the same two on the 386SX-20 cycle
//      model (tools/cyclemodel/report.js --args)
//   3. raycastr-host /SHOT of the crop frame per variant; error columns marked in red
//   4. the error-against-f/s plots (gnuplot, pngcairo)
"use strict";
const fs = require("fs");
const path = require("path");
const { execFileSync } = require("child_process");
const root = path.resolve(__dirname, "../..");
const harness = require(path.join(root, "tools/harness/lib"));
const cli = require(path.join(root, "tools/harness/lib/cli"));

const USAGE = `usage: node tools/accuracy/report.js [--build DIR] [--frames N] [--no-bench | --only NAME] [--out DIR]
Regenerates DIR/accuracy.md and DIR/accuracy/*.png (default DIR: docs/) from
the build in --build (default build/): the accuracy suite, then /BENCH per
variant in DOSBox-X and on the 386SX-20 cycle model (dosbox-debug traces).
  --frames N   /BENCH /FRAMES:N (default 0: the whole 678-frame walk)
  --no-bench   the f/s of docs/accuracy/bench.json (the last measured)
  --only NAME  measure variant NAME again, the others from bench.json`;
const VARIANTS = ["seed", "fine", "dda", "float"];
const { values: opt } = cli.parse(USAGE, { options: {
  build: { type: "string", default: path.join(root, "build") }, frames: { type: "string", default: "0" },
  "no-bench": { type: "boolean", default: false }, only: { type: "string" },
  out: { type: "string", default: path.join(root, "docs") } } });
if (opt.only && !VARIANTS.includes(opt.only)) cli.fail(USAGE, `no variant ${opt.only} (${VARIANTS.join(", ")})`);
if (!/^\d+$/.test(opt.frames)) cli.fail(USAGE, `--frames ${opt.frames} is not a count`);
const build = path.resolve(opt.build);
const frames = +opt.frames; // 0: the whole /BENCH walk (678 frames), as the cycle model traces
const docDir = path.resolve(opt.out), outDir = path.join(docDir, "accuracy");
const ACCURACY = path.join(build, "tools/accuracy/accuracy");
for (const f of [ACCURACY, path.join(build, "RAYCASTR.EXE"), path.join(build, "raycastr-host")])
  if (!fs.existsSync(f)) cli.fail(USAGE, `no ${f}: build first (cmake --build build)`);
fs.mkdirSync(outDir, { recursive: true });

// ---- 1. accuracy ------------------------------------------------------------
// The suite's table, the error figures and the crop frame's POV; the tool
// runs as a child that ends with this process (cli.js).
let suite, acc, fx, fy, fdeg;
async function accuracy() {
  suite = (await cli.output(ACCURACY, ["--suite", path.join(root, "data")])).trim();
  acc = JSON.parse(await cli.output(ACCURACY, [path.join(root, "data")]));
  [fx, fy, fdeg] = acc.frame;
}

// ---- 2. bench ---------------------------------------------------------------
// One variant on one path ("asm": the default, "C++": /C) on both meters.
const PATHS = { asm: "", "C++": " /C" };
async function bench(v, sw) {
  const r = await harness.run({ exe: path.join(build, "RAYCASTR.EXE"), data: path.join(build, "data"),
    args: `/BENCH${frames ? ` /FRAMES:${frames}` : ""} /P:${v}${sw}`, cycles: "fixed 3000", timeoutMs: 600000 });
  const fps = /^Frame rate: +(\d+\.\d\d) f\/s$/m.exec(r.lines.join("\n"));
  const cast = /^ +Cast: +(\d+\.\d\d) ms\/frame/m.exec(r.lines.join("\n"));
  if (!fps || !cast) throw new Error(`${v}${sw}: no report: ${r.lines.join(" | ")}`);
  return { fps: +fps[1], cast: +cast[1] };
}
// The cycle model runs as a child that ends its tmux servers when this one is interrupted.
async function model(v, sw) {
  const json = path.join(build, `accuracy_model_${v}${sw.replace(/\W/g, "")}.json`);
  const status = await cli.run(process.execPath, [path.join(root, "tools/cyclemodel/report.js"), "--exe", path.join(build, "RAYCASTR.EXE"),
    "--data", path.join(build, "data"), "--map", path.join(build, "dos/RAYCASTR.EXE.map"), "--args", `/P:${v}${sw}`, "--json", json],
  { stdio: ["ignore", "ignore", "inherit"] });
  if (status !== 0) throw new Error(`tools/cyclemodel/report.js --args /P:${v}${sw}: exit ${status}`);
  return +JSON.parse(fs.readFileSync(json)).machines["386SX-20"].fps.toFixed(2);
}

// ---- 3. crops ---------------------------------------------------------------
const { x: VIEW_X, y: VIEW_Y, w: VIEW_W, h: VIEW_H } = require(path.join(root, "tools/harness/lib/layout"))
  .geometry(path.join(build, "RAYCASTR.EXE")).view, SCALE = 2;
function crop(v, marks) {
  const pcx = path.join(build, `accuracy_${v}.pcx`);
  execFileSync(path.join(build, "raycastr-host"), ["data/DEMO.SCN", `/POV:${fx},${fy},${fdeg}`, `/P:${v}`, `/SHOT:${pcx}`], { cwd: root });
  const img = harness.decodePcx(fs.readFileSync(pcx));
  const W = VIEW_W * SCALE, H = (VIEW_H + 6) * SCALE, data = Buffer.alloc(W * H * 4);
  const marked = new Set(marks);
  for (let y = 0; y < VIEW_H + 6; y++)
    for (let x = 0; x < VIEW_W; x++) {
      let c;
      if (y >= VIEW_H) c = marked.has(x) ? [255, 0, 0] : [0, 0, 0];        // the marker strip below
      else {
        const o = ((VIEW_Y + y) * img.width + VIEW_X + x) * 4;
        c = [img.data[o], img.data[o + 1], img.data[o + 2]];
        if (marked.has(x) && (y < 3 || y >= VIEW_H - 3)) c = [255, 0, 0];
      }
      for (let dy = 0; dy < SCALE; dy++)
        for (let dx = 0; dx < SCALE; dx++) {
          const p = ((y * SCALE + dy) * W + x * SCALE + dx) * 4;
          data[p] = c[0]; data[p + 1] = c[1]; data[p + 2] = c[2]; data[p + 3] = 255;
        }
    }
  fs.writeFileSync(path.join(outDir, `frame_${v}.png`), harness.encodePng({ width: W, height: H, data }));
}

// ---- 4. plots ----------------------------------------------------------------
// Error (y) against f/s (x) on both meters side by side: one colour a
// variant, asm filled, C++ (/C) open, the two joined; the key names them.
function plot(cost, err, file, ylabel) {
  const dat = path.join(build, `accuracy_${file}.dat`);
  fs.writeFileSync(dat, VARIANTS.map((v, n) => [n, v, cost[v].asm.fps, cost[v]["C++"].fps, cost[v].asm.model, cost[v]["C++"].model, err(v)].join(" ")).join("\n") + "\n");
  const colours = ["#c00000", "#008000", "#0000c8", "#a000a0"];
  const panel = (title, a, c) => [
    `set title "${title}"`,
    ...VARIANTS.map((v, n) => `set style line ${n + 1} lc rgb "${colours[n]}" lw 2 pt 7 ps 1.6`),
    ...VARIANTS.map((v, n) => `set style line ${n + 11} lc rgb "${colours[n]}" lw 2 pt 6 ps 1.6`),
    "plot " + VARIANTS.map((v, n) => [
      `'${dat}' every ::${n}::${n} using ${a}:7 with points ls ${n + 1} title "${v} asm"`,
      `'${dat}' every ::${n}::${n} using (column(${a})):7:(column(${c}) - column(${a})):(0) with vectors nohead ls ${n + 1} notitle`,
      `'${dat}' every ::${n}::${n} using ${c}:7 with points ls ${n + 11} title "${v} /C"`].join(", ")).join(", "),
  ];
  const script = [
    `set terminal pngcairo size 1100,460 font "DejaVu Sans,11"`,
    `set output '${path.join(outDir, file)}'`,
    "set multiplot layout 1,2",
    "set grid", "set key outside right top vertical spacing 1.2", "set xrange [0:*]", "set yrange [0:*]", "set offsets 0, 2, graph 0.1, 0",
    `set ylabel "${ylabel}"`,
    'set xlabel "frames/s"',
    ...panel("DOSBox-X, cycles fixed 3000", 3, 4),
    ...panel("386SX-20 cycle model", 5, 6),
    "unset multiplot",
  ].join("\n");
  execFileSync("gnuplot", [], { input: script });
}

// ---- the document -------------------------------------------------------------
async function main() {
  await accuracy();
  let cost = {};
  const cache = path.join(root, "docs/accuracy/bench.json"), only = opt.only;
  if ((opt["no-bench"] || only) && fs.existsSync(cache)) cost = JSON.parse(fs.readFileSync(cache));
  if (!opt["no-bench"]) {
    for (const v of VARIANTS.filter((n) => !only || n === only)) {
      cost[v] = {};
      for (const [p, sw] of Object.entries(PATHS)) {
        cost[v][p] = { ...(await bench(v, sw)), model: await model(v, sw) };
        console.error(`${v} ${p}: ${cost[v][p].fps} f/s (cast ${cost[v][p].cast} ms), 386SX-20 model ${cost[v][p].model} f/s`);
      }
    }
    fs.writeFileSync(path.join(outDir, "bench.json"), JSON.stringify(cost, null, 1) + "\n");
  }
  for (const v of VARIANTS) crop(v, acc.marks[v]);
  plot(cost, (v) => acc.variants[v].dist_max, "error_vs_fps.png", "max distance error (units)");
  plot(cost, (v) => acc.variants[v].ideal_height_mean, "ideal_vs_fps.png", "mean height error against the ideal camera (px)");
  const row = (v) => {
    const a = acc.variants[v];
    return `| \`${v}\` | ${a.wrong_style} (${a.strict_wrong_style}) | ${a.see_through} | ${a.spikes} | ` +
      `${a.tex_max} / ${a.tex_mean.toFixed(4)} | ${a.dist_max.toFixed(3)} / ${a.dist_mean.toFixed(3)} | ${(a.rel_max * 100).toFixed(2)} % / ${(a.rel_mean * 100).toFixed(3)} % | ` +
      `${a.height_max} / ${a.height_mean.toFixed(4)} (${a.height_off}) | ${a.ideal_height_max} / ${a.ideal_height_mean.toFixed(3)} | ${a.range_violations} |`;
  };
  const seed = cost.seed.asm;
  const speed = (v) => {
    const a = cost[v].asm, c = cost[v]["C++"], pct = (x, y) => `${((x / y - 1) * 100).toFixed(1)} %`;
    return `| \`${v}\` | ${a.fps.toFixed(2)} | ${c.fps.toFixed(2)} | ${a.cast.toFixed(2)} | ${c.cast.toFixed(2)} | ${pct(a.fps, seed.fps)} | ` +
      `${a.model.toFixed(2)} | ${c.model.toFixed(2)} | ${pct(a.model, seed.model)} |`;
  };
  const tmpl = fs.readFileSync(path.join(__dirname, "accuracy.md.in"), "utf8");
  const table = ["| variant | wrong style (strict) | see-through | spikes | texcol err max / mean | distance err max / mean (units) | relative max / mean | height err px max / mean (columns off) | vs ideal camera: height px max / mean | >32-bit |",
    "|---|---|---|---|---|---|---|---|---|---|", ...VARIANTS.map(row)].join("\n");
  const speeds = ["| variant | DOSBox-X asm f/s | DOSBox-X /C f/s | asm cast ms/frame | /C cast ms/frame | fastest against seed asm | 386SX-20 asm f/s | 386SX-20 /C f/s | fastest against seed asm |",
    "|---|---|---|---|---|---|---|---|---|", ...VARIANTS.map(speed)].join("\n");
  const d = cost.dda.asm, pinhole = `The pinhole camera in asm, \`dda\`: ${d.fps.toFixed(2)} f/s against the seed asm's ${seed.fps.toFixed(2)} ` +
    `on DOSBox-X (${((d.fps / seed.fps - 1) * 100).toFixed(1)} %), ${d.model.toFixed(2)} against ${seed.model.toFixed(2)} on the 386SX-20 model ` +
    `(${((d.model / seed.model - 1) * 100).toFixed(1)} %); the target is within 10 %.`;
  const doc = tmpl.replace("@TABLE@", table).replace("@SPEED@", speeds).replace("@PINHOLE@", pinhole).replace("@SUITE@", suite).replace(/@POVS@/g, acc.povs).replace("@SCENE_POVS@", acc.scene_povs)
    .replace("@HARD_POVS@", acc.hard_povs).replace("@COLUMNS@", acc.variants.seed.columns).replace(/@FRAMES@/g, frames)
    .replace(/@FRAME@/g, `${fx},${fy},${fdeg}`)
    .replace("@MARKS@", VARIANTS.map((v) => `\`${v}\` ${acc.marks[v].length}`).join(", "));
  fs.writeFileSync(path.join(docDir, "accuracy.md"), doc);
  console.error(`wrote ${path.join(docDir, "accuracy.md")} and ${outDir}/*.png`);
}
main().catch((e) => { console.error(e.message); process.exit(1); });

// readme.js -- the README's raycastr-run example, run as printed (from the
// top of the tree, build/ as tools/dev.sh makes it): it must wait for the
// program, shoot the game's screen (not the DOSBox banner or black) and end
// with the report and errorlevel 0.  And the sample report README.md and
// dist/README.TXT print: RAYCASTR /BENCH in DOSBox-X at fixed 3000 cycles
// must print exactly those lines, and README.md's /VSYNC figure must be
// /BENCH /VSYNC's (within 2 %: it moves between runs).
// ctest: timeout 400
"use strict";
const fs = require("fs");
const path = require("path");
const { execSync } = require("child_process");
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { harness, paths } = require("./common");

const ROOT = path.resolve(__dirname, "../..");

// The lines of the first fenced block after `intro` (README.md), or of the
// two-space indented block after it (README.TXT, CR LF).
function sample(file, intro, indented) {
  const text = fs.readFileSync(path.join(ROOT, file), "latin1").replace(/\r\n/g, "\n");
  const at = text.indexOf(intro);
  assert.ok(at >= 0, `${file} has the sample report after "${intro}"`);
  const rest = text.slice(at).split("\n");
  if (!indented) {
    const start = rest.findIndex((l) => l === "```"), end = rest.findIndex((l, i) => i > start && l === "```");
    return rest.slice(start + 1, end);
  }
  const start = rest.findIndex((l) => l.startsWith("  "));
  const end = rest.findIndex((l, i) => i > start && !l.startsWith("  "));
  return rest.slice(start, end).map((l) => l.slice(2));
}

// A /BENCH stage line and the Start-up line: PIT-measured, they move by
// 0.01 between runs, so the test compares them within 0.05 (and 1 % of a
// stage's share).
const STAGE = /^( *\w+): +(\d+\.\d\d) ms\/frame +(\d+)%$/;
const STARTUP = /^(Start-up): (\d+\.\d\d) s$/;
// Ticks are the walk's whole BIOS ticks: where its start falls against the
// 18.2 Hz tick moves between runs as Start-up does, so a walk that ends
// near a tick counts one more or one less; Frame rate and Shown, Frames
// over Ticks, then move by one tick's share of the rate.
const TICKS = /^( Ticks): (\d+)$/;
const RATE = /^(Frame rate|Shown): +(\d+\.\d\d) f\/s$/;
const timed = (l) => STAGE.exec(l) ?? STARTUP.exec(l) ?? TICKS.exec(l) ?? RATE.exec(l);
const stageless = (l) => timed(l)?.[1] ?? l;
const ticksOf = (lines) => Number(lines.map((l) => TICKS.exec(l)).find(Boolean)?.[2]);
// Two rates within one tick's share of the rate (and the last digit).
const sameRate = (a, b, ticks) => Math.abs(a - b) <= b / ticks + 0.01;

test("sample report", async () => {
  const bench = (args) => harness.run({ ...paths(), args, cycles: "fixed 3000", timeoutMs: 300000 });
  const plain = await bench("/BENCH"), vsync = await bench("/BENCH /VSYNC");
  const printed = [plain.title, ...plain.lines];
  for (const [file, intro, indented] of [["README.md", "The report (here of `RAYCASTR /BENCH`", false],
    ["dist/README.TXT", "After ESC (or /FRAMES:n) RAYCASTR returns", true]]) {
    const shown = sample(file, intro, indented);
    assert.deepEqual(shown.map(stageless), printed.map(stageless), `${file}'s sample report is what RAYCASTR /BENCH prints (DOSBox-X, fixed 3000)`);
    const ticks = ticksOf(printed);
    shown.forEach((l, i) => {
      const [a, b] = [timed(l), timed(printed[i])];
      if (TICKS.test(l)) assert.ok(Math.abs(a[2] - b[2]) <= 1, `${file}: "${l}" within one tick of "${printed[i]}"`);
      else if (RATE.test(l)) assert.ok(sameRate(+a[2], +b[2], ticks), `${file}: "${l}" within one tick's share of "${printed[i]}"`);
      else if (a) assert.ok(Math.abs(a[2] - b[2]) <= 0.05 && Math.abs((a[3] ?? 0) - (b[3] ?? 0)) <= 1, `${file}: "${l}" within 0.05, 1 % of "${printed[i]}"`);
    });
  }
  const fps = (r) => /^Frame rate: +(\d+\.\d\d) f\/s$/m.exec(r.lines.join("\n"))?.[1];
  const m = /`\/VSYNC`: (\d+\.\d\d) f\/s instead of (\d+\.\d\d)\b/.exec(fs.readFileSync(path.join(ROOT, "README.md"), "utf8"));
  // The retrace waits follow the emulator's display timing, so /VSYNC's
  // rate moves between runs (27.01 to 27.12 seen): within 2 %.
  assert.ok(m && Math.abs(m[1] / fps(vsync) - 1) <= 0.02 && sameRate(+m[2], +fps(plain), ticksOf(plain.lines)),
    `README.md's "/VSYNC: ${m?.[1]} f/s instead of ${m?.[2]}" = /BENCH /VSYNC ${fps(vsync)} (within 2 %), /BENCH ${fps(plain)} (within a tick)`);
});

test("readme", async () => {
  const check = (ok, msg) => assert.ok(ok, msg);
  paths();
  const readme = fs.readFileSync(path.join(ROOT, "README.md"), "utf8");
  const m = /```\n(node tools\/harness\/bin\/raycastr-run\.js[^`]*?)```/.exec(readme);
  check(m !== null, "README has the raycastr-run example");
  if (!m) return;
  const cmd = m[1].replace(/\\\n\s*/g, " ").trim();
  fs.rmSync(path.join(ROOT, "frame.png"), { force: true });
  const out = execSync(cmd, { cwd: ROOT, encoding: "utf8", timeout: 120000 });
  check(/errorlevel: 0/.test(out) && /Frame rate:/.test(out), `runs to the report: ${JSON.stringify(out.split("\n").slice(0, 4))}`);
  const png = path.join(ROOT, "frame.png");
  check(fs.existsSync(png), "frame.png written");
  if (fs.existsSync(png)) {
    const img = harness.decodePng(fs.readFileSync(png));
    const colours = new Set();
    for (let i = 0; i < img.data.length; i += 4 * 97) colours.add(img.data.readUInt32LE?.(i) ?? (img.data[i] << 16 | img.data[i + 1] << 8 | img.data[i + 2]));
    check(img.width === 640 && img.height === 400 && colours.size > 20, `frame.png is the game's 640x400 screen (${img.width}x${img.height}, ${colours.size} colours)`);
    fs.rmSync(png);
  }
});

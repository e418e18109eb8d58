// firstrun.js -- what a new user meets first (issue 14): the title line
// before the load, /? in DOS paths within 79 columns, /P:float refused
// without a coprocessor, waitVideo ending when the program exits in text
// mode, the harness's key names, and the vertical-retrace line of the report.
// ctest: timeout 240
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { harness, paths } = require("./common");
const keys = require("../../tools/harness/lib/keys");

test("firstrun", async () => {
  const check = (ok, msg) => assert.ok(ok, msg);
  const base = { ...paths(), cycles: "fixed 50000", timeoutMs: 90000 };

  const help = await harness.run({ ...base, args: "/?" });
  check(help.errorlevel === 0 && help.lines.some((l) => l.includes("DATA\\DEMO.SCN")), "/? names DATA\\DEMO.SCN");
  check(!help.lines.some((l) => l.includes("data/")), "/? has no Unix paths");
  const long = help.lines.filter((l) => l.length > 79);
  check(long.length === 0, `/? lines within 79 columns: ${JSON.stringify(long)}`);

  const play = await harness.run({ ...base, args: "/FRAMES:5" });
  check(play.title === 'RAYCASTR 1.0: DATA\\DEMO.SCN, "Demo maze"', `title line first: ${JSON.stringify(play.title)}`);
  check(play.lines.includes("Retrace: waited"), "play waits for the retrace");
  check(play.lines.some((l) => /^Start-up: \d+\.\d\d s$/.test(l)), "report has Start-up");

  const bench = await harness.run({ ...base, args: "/BENCH /FRAMES:5" });
  check(bench.lines.includes("Retrace: not waited"), "/BENCH does not wait");
  const vsync = await harness.run({ ...base, args: "/BENCH /VSYNC /FRAMES:5" });
  check(vsync.lines.includes("Retrace: waited"), "/BENCH /VSYNC waits");

  const nofpu = await harness.run({ ...base, args: "/P:float /FRAMES:2", fpu: false });
  check(nofpu.errorlevel === 1 && nofpu.lines.length === 1 && /needs a 387/.test(nofpu.lines[0]),
    `no FPU: /P:float refused, errorlevel 1: ${nofpu.errorlevel} ${JSON.stringify(nofpu.lines)}`);
  const fpu = await harness.run({ ...base, args: "/P:float /FRAMES:2" });
  check(fpu.errorlevel === 0, `with the FPU /P:float runs: ${fpu.errorlevel}`);

  // A POV inside a wall: the program exits in text mode; waitVideo and
  // waitDrawn must end.
  const wall = await harness.run({ ...base, args: "/POV:0,0,0", timeoutMs: 90000,
    keys: [{ waitVideo: "640x400" }, { waitDrawn: true }, { tap: "ESC" }] });
  check(wall.errorlevel === 1 && /inside a wall/.test(wall.lines[0] ?? ""), `waitVideo and waitDrawn end with the program: ${JSON.stringify(wall.lines)}`);

  for (const k of ["PLUS", "+", "-", "MINUS", "EQUAL", "KP_PLUS", "KP_MINUS", "KP_5", "kp_enter"])
    check(Number.isInteger(keys.keyCode(k)), `key name ${k} -> ${keys.keyCode(k)}`);
  check(keys.keyCode("+") === keys.keyCode("EQUAL") && keys.keyCode("-") === keys.keyCode("MINUS"), "+ is the =/+ key, - is MINUS");
});

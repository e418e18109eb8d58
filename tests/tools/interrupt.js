// interrupt.js -- the long tools end their emulators with them.  Each is
// started, left to run until its emulator is up (a dosbox, dosbox-debug or
// tmux process of its own: a descendant, or a tmux server named after one
// of them, since tmux servers detach), sent SIGINT or SIGTERM, and then
// none of those processes may remain:
//   tools/cyclemodel/report.js   a dosbox-debug trace in a tmux server
//   tools/accuracy/report.js     its first child (the accuracy suite, or the
//                                cyclemodel trace: both through cli.js)
//   raycastr-run.js dosbox074    DOSBox 0.74 as a child process
//   node tests/tools/interrupt.js BUILD_DIR   (exit 77: dosbox-debug, tmux or dosbox missing)
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const fs = require("fs");
const os = require("os");
const path = require("path");
const { spawn, spawnSync } = require("child_process");

const ROOT = path.resolve(__dirname, "../..");
const build = path.resolve(process.argv[2] || path.join(ROOT, "build"));
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

if (spawnSync("sh", ["-c", "command -v dosbox-debug && command -v tmux && command -v dosbox"]).status !== 0) {
  console.log("dosbox-debug, tmux or dosbox missing: skipped");
  process.exit(77);
}

// pid -> { ppid, comm, cmdline } of every process now.
function processes() {
  const all = new Map();
  for (const d of fs.readdirSync("/proc").filter((n) => /^\d+$/.test(n))) {
    try {
      const stat = fs.readFileSync(`/proc/${d}/stat`, "utf8");
      const ppid = Number(stat.slice(stat.lastIndexOf(")") + 2).split(" ")[1]);
      const comm = stat.slice(stat.indexOf("(") + 1, stat.lastIndexOf(")"));
      all.set(Number(d), { ppid, comm, cmdline: fs.readFileSync(`/proc/${d}/cmdline`, "utf8").replace(/\0/g, " ") });
    } catch { /* ended meanwhile */ }
  }
  return all;
}

// The tool's own processes: descendants, and tmux servers (with theirs)
// whose socket names one of them (trace.js: -L cyclemodel-PID-...).
function owned(root) {
  const all = processes(), mine = new Set([root]);
  for (let grew = true; grew;) {
    grew = false;
    for (const [pid, p] of all) {
      if (mine.has(pid)) continue;
      const sock = /-L cyclemodel-(\d+)-/.exec(p.cmdline);
      if (mine.has(p.ppid) || (sock && mine.has(Number(sock[1])))) { mine.add(pid); grew = true; }
    }
  }
  mine.delete(root);
  return new Map([...mine].map((pid) => [pid, all.get(pid)]));
}

const alive = (pid) => { try { process.kill(pid, 0); return fs.readFileSync(`/proc/${pid}/stat`, "utf8").split(") ")[1][0] !== "Z"; } catch { return false; } };

async function interrupted(args, signal, emulator) {
  const child = spawn(process.execPath, args, { cwd: ROOT, stdio: ["ignore", "ignore", "pipe"] });
  let err = "";
  child.stderr.on("data", (d) => (err += d));
  const exited = new Promise((r) => child.on("exit", (code, sig) => r({ code, sig })));
  const seen = new Map();
  let up = false;
  for (const t0 = Date.now(); !up && Date.now() - t0 < 240000 && child.exitCode === null; await sleep(250)) {
    for (const [pid, p] of owned(child.pid)) seen.set(pid, p);
    up = [...seen.values()].some((p) => emulator.test(p.comm));
  }
  assert.ok(up, `${args[0]}: its emulator (${emulator}) started within 240 s (seen: ${[...seen.values()].map((p) => p.comm).join(" ")}; stderr: ${err.slice(-500)})`);
  await sleep(1000);
  for (const [pid, p] of owned(child.pid)) seen.set(pid, p);
  child.kill(signal);
  const end = await Promise.race([exited, sleep(60000).then(() => null)]);
  assert.ok(end, `${args[0]} ended within 60 s of ${signal}`);
  for (const t0 = Date.now(); [...seen.keys()].some(alive) && Date.now() - t0 < 15000;) await sleep(200);
  const left = [...seen].filter(([pid]) => alive(pid));
  for (const [pid] of left) try { process.kill(pid, "SIGKILL"); } catch { /* gone */ }
  assert.deepEqual(left.map(([pid, p]) => `${pid} ${p.cmdline}`), [], `${args[0]}: after ${signal} none of its ${seen.size} processes remains`);
  assert.ok(end.code !== 0 && !/^\s+at .+:\d+/m.test(err), `${args[0]}: non-zero exit (${end.code}, ${end.sig}), no stack trace`);
  console.log(`${args[0]}: ${signal} ended it and its ${seen.size} processes (${[...new Set([...seen.values()].map((p) => p.comm))].join(", ")})`);
}

test("long tools end their emulators on SIGINT and SIGTERM", async (t) => {
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), "interrupt-"));
  const exe = path.join(build, "RAYCASTR.EXE"), data = path.join(build, "data");
  try {
    await t.test("cyclemodel/report.js, SIGINT", () => interrupted(["tools/cyclemodel/report.js", "--exe", exe, "--data", data,
      "--map", path.join(build, "dos/RAYCASTR.EXE.map"), "--args", "/FRAMES:400", "--windows", "300", "--frames", "1",
      "--json", path.join(tmp, "model.json")], "SIGINT", /^dosbox-debug$/));
    await t.test("accuracy/report.js, SIGTERM", () => interrupted(["tools/accuracy/report.js", "--build", build, "--frames", "2",
      "--only", "seed", "--out", tmp], "SIGTERM", /^(accuracy|dosbox-debug)$/));
    await t.test("raycastr-run.js --emulator dosbox074, SIGINT", () => interrupted(["tools/harness/bin/raycastr-run.js", "--exe", exe,
      "--data", data, "--emulator", "dosbox074", "--args", "/BENCH", "--timeout", "600"], "SIGINT", /^dosbox$/));
  } finally {
    fs.rmSync(tmp, { recursive: true, force: true });
  }
});

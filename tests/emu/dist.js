// dist.js -- the release archive as a user gets it: RAYCASTR.ZIP holds
// one folder, RAYCASTR\, and in it exactly RAYCASTR.EXE, DATA\ (every
// data/ file, upper case), DOSBOX.CFG and README.TXT, every name 8.3; the
// text files have CR LF line ends; DOSBOX.CFG has every setting of the
// tree's dosbox.conf; README.TXT lists every switch `raycastr-host /?` does
// and names no file the archive lacks, and its DOSBox commands, typed as
// printed after its `cd RAYCASTR`, load DOSBOX.CFG (the Linux one with no
// ALSA line).  Unzipped into an empty directory,
// RAYCASTR\ alone becomes C: (as `cd RAYCASTR` then DOSBox would make it),
// and `C:\RAYCASTR.EXE` with no arguments finds DATA\DEMO.SCN itself, runs
// in mode 13h until ESC and reports.
//   node dist.js RAYCASTR.ZIP DATA_DIR RAYCASTR-HOST
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const fs = require("fs");
const os = require("os");
const path = require("path");
const { execFileSync, spawn, spawnSync } = require("child_process");
const { harness, checkReport, positionLine, DRAWN, RUNNING } = require("./common");
const { geometry } = require("../../tools/harness/lib/layout");

const [zip, dataDir, host] = process.argv.slice(2);
const ROOT = path.resolve(__dirname, "../..");

function expectedNames() {
  const data = fs.readdirSync(dataDir).filter((n) => !n.startsWith(".")).map((n) => `DATA/${n.toUpperCase()}`);
  return ["RAYCASTR.EXE", "DOSBOX.CFG", "README.TXT", ...data].map((n) => `RAYCASTR/${n}`).sort();
}

// "section key" -> value of a DOSBox config; comments and autoexec aside.
function settings(text) {
  const out = {};
  let section = "";
  for (const line of text.split(/\r?\n/)) {
    const h = /^\[(\w+)\]$/.exec(line), kv = /^(\w+)=(.*)$/.exec(line);
    if (h) section = h[1];
    else if (kv && section !== "autoexec") out[`${section} ${kv[1]}`] = kv[2];
  }
  return out;
}

// coreutils' stdbuf library: DOSBox's stdout line-buffered into a pipe.
const STDBUF = ["/usr/libexec/coreutils/libstdbuf.so", "/usr/lib/coreutils/libstdbuf.so"].find((f) => fs.existsSync(f));

// A command README.TXT gives, typed in the folder the ZIP unpacked into:
// DOSBox (headless, SDL's dummy video) until it has set up its sound and
// MIDI (the ALSA lines come before), then stopped.  Its console lines.
async function typed(dir, command) {
  const env = { ...process.env, SDL_VIDEODRIVER: "dummy", LD_PRELOAD: STDBUF, _STDBUF_O: "L" };
  delete env.SDL_AUDIODRIVER;                                // only the command may set it
  const child = spawn("bash", ["-c", `cd RAYCASTR && ${command}`], { cwd: dir, detached: true, env, stdio: ["ignore", "pipe", "pipe"] });
  let out = "";
  const ended = new Promise((resolve) => child.on("exit", resolve));
  const seen = new Promise((resolve) => {
    const take = (d) => { out += d; if (/MIDI:Opened device/.test(out)) resolve(); };
    child.stdout.on("data", take);
    child.stderr.on("data", take);
  });
  const timer = new Promise((resolve) => setTimeout(resolve, 60000));
  await Promise.race([seen, ended, timer]);
  try { process.kill(-child.pid, "SIGKILL"); } catch { /* ended */ }
  await ended;
  assert.match(out, /MIDI:Opened device/, `\`${command}\` started DOSBox to its MIDI set-up within 60 s: ${JSON.stringify(out.slice(-400))}`);
  return out.split("\n");
}

async function commands(dir) {
  const readme = fs.readFileSync(path.join(dir, "RAYCASTR", "README.TXT"), "latin1");
  const given = [...readme.matchAll(/^ {2}((?:SDL_AUDIODRIVER=dummy )?dosbox .*)\r$/gm)].map((m) => m[1]);
  assert.ok(given.length === 2 && readme.includes("  cd RAYCASTR\r\n"), `README.TXT gives cd RAYCASTR and two dosbox commands: ${given.join(" / ")}`);
  for (const command of given) {
    const lines = await typed(dir, command);
    assert.ok(lines.some((l) => /^CONFIG:Loading primary settings from config file DOSBOX\.CFG\s*$/.test(l)), `\`${command}\` loads DOSBOX.CFG`);
    const alsa = lines.filter((l) => /ALSA/.test(l));
    if (command.startsWith("SDL_AUDIODRIVER=dummy")) assert.deepEqual(alsa, [], `\`${command}\` prints no ALSA line`);
  }
}

// `unzip -Z1` lists one member a line.
const members = () => execFileSync("unzip", ["-Z1", zip], { encoding: "latin1" }).split("\n").filter(Boolean).sort();

// Every line, the last one too, ends in CR LF; no bare CR or LF anywhere.
function onlyCrLf(buf) {
  const t = buf.toString("latin1");
  return t.endsWith("\r\n") && !/\r(?!\n)|(?<!\r)\n/.test(t);
}

function checkText(dir) {
  const readme = fs.readFileSync(path.join(dir, "README.TXT"));
  const conf = fs.readFileSync(path.join(dir, "DOSBOX.CFG"));
  assert.ok(onlyCrLf(readme), "README.TXT has only CR LF line ends");
  assert.ok(onlyCrLf(conf), "DOSBOX.CFG has only CR LF line ends");
  const c = settings(conf.toString("latin1")), tree = settings(fs.readFileSync(path.join(ROOT, "dosbox.conf"), "latin1"));
  const differ = Object.keys(tree).filter((k) => c[k] !== tree[k]);
  assert.deepEqual(differ, [], `DOSBOX.CFG has every setting of dosbox.conf${differ.map((k) => `; ${k}=${c[k]} there, ${tree[k]} in dosbox.conf`).join("")}`);
  assert.ok(c["cpu cputype"] === "386" && c["cpu cycles"] === "fixed 3000", "DOSBOX.CFG: cputype=386, cycles=fixed 3000");
  const text = conf.toString("latin1");
  assert.ok(/^mount c \.\r$/m.test(text) && /^RAYCASTR\.EXE\r$/m.test(text), "DOSBOX.CFG mounts its own folder and starts RAYCASTR.EXE");
  const help = execFileSync(host, ["/?"], { encoding: "latin1" });
  const switches = [...help.matchAll(/^\s+(\/\S+)/gm)].map((m) => m[1]);
  const missing = switches.filter((s) => !readme.toString("latin1").includes(s));
  assert.ok(switches.length > 0 && missing.length === 0, `README.TXT lists every switch of /? (${switches.join(" ")})${missing.length ? "; missing " + missing.join(" ") : ""}`);
  // Every upper-case 8.3 name it gives (DATA\HARD.SCN, DOSBOX.CFG ...) is
  // in the folder; names it makes up (RAYSHnnn.PCX, file.pcx) are not 8.3
  // upper case.
  const named = [...readme.toString("latin1").matchAll(/(DATA\\)?\b([A-Z0-9_-]{1,8}\.[A-Z]{3,4})\b/g)];
  const absent = named.filter((m) => !fs.existsSync(path.join(dir, m[1] ? "DATA" : "", m[2])) &&
                                     !(!m[1] && fs.existsSync(path.join(dir, "DATA", m[2]))));
  assert.ok(named.length > 0 && absent.length === 0, `README.TXT names only files the ZIP has${absent.length ? "; not there: " + absent.map((m) => m[0]).join(" ") : ""}`);
}

test("dist", async (t) => {
  await t.test("members", () => {
    const got = members(), want = expectedNames();
    assert.ok(JSON.stringify(got) === JSON.stringify(want), `ZIP holds exactly ${want.length} files: ${got.join(" ")}`);
    const long = got.filter((n) => !/^[A-Z0-9_-]{1,8}(\.[A-Z0-9_-]{1,3})?$/.test(path.basename(n)));
    assert.deepEqual(long, [], "every name in the ZIP is 8.3, as DOS shows it");
  });
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "raycastr-dist-"));
  try {
    execFileSync("unzip", ["-q", zip, "-d", dir]);
    const top = path.join(dir, "RAYCASTR");
    await t.test("one top folder", () => assert.deepEqual(fs.readdirSync(dir), ["RAYCASTR"]));
    await t.test("text files", () => checkText(top));
    const dosbox = spawnSync("sh", ["-c", "command -v dosbox"]).status === 0;
    await t.test("README.TXT's DOSBox commands as typed", { skip: !(dosbox && STDBUF) && "no dosbox or no libstdbuf" }, () => commands(dir));
    await t.test("runs unzipped", async () => {
      const r = await harness.run({
        drive: top, exe: "RAYCASTR.EXE", cycles: "fixed 20000", timeoutMs: 90000,
        layout: geometry(path.join(path.dirname(host), "RAYCASTR.EXE")), keys: [DRAWN, RUNNING, { tap: "ESC" }],
      });
      checkReport(r.lines);
      assert.equal(positionLine(r.lines), "Position: 224 288 0.00", `DEMO.SCN's start position: ${positionLine(r.lines)}`);
      assert.equal(r.errorlevel, 0, `errorlevel ${r.errorlevel} = 0`);
    });
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
});

// dosbox074.js -- the same run in Debian's DOSBox 0.74, headless (SDL dummy
// drivers), a second emulator independent of DOSBox-X.  No keys: the program
// must end by itself (e.g. /FRAMES:n); its output goes to a log on C:.
"use strict";
const fs = require("fs");
const os = require("os");
const path = require("path");
const { spawn } = require("child_process");
const { makeBatch, parseConsole } = require("./batch");
const { driveFor } = require("./files");

const LOG = "RUNLOG.TXT";

function dosboxConf(dir, { cputype, cycles }) {
  return `[cpu]\ncore=normal\ncputype=${cputype}\ncycles=${cycles}\n` +
    "[mixer]\nnosound=true\n[speaker]\npcspeaker=false\n" +
    `[autoexec]\nmount c "${dir}"\nc:\ncall RUN.BAT\nexit\n`;
}

async function runDosbox074(opts) {
  const { exe, args = "", cputype = "386", cycles = "fixed 3000",
    timeoutMs = 60000, readFiles = [], keepDir = false } = opts;
  if (opts.keys && opts.keys.length) throw new Error("DOSBox 0.74 runs take no key script");
  const t0 = Date.now();
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "raycastr-"));
  try {
    for (const f of driveFor(opts)) {
      fs.mkdirSync(path.dirname(path.join(dir, f.path)), { recursive: true });
      fs.writeFileSync(path.join(dir, f.path), f.contents);
    }
    const program = path.basename(exe).toUpperCase();
    fs.writeFileSync(path.join(dir, "RUN.BAT"), makeBatch({ program, args, logFile: LOG }));
    fs.writeFileSync(path.join(dir, "dosbox.conf"), dosboxConf(dir, { cputype, cycles }));
    const log = await spawnDosbox(path.join(dir, "dosbox.conf"), timeoutMs, () => readLog(dir));
    const raw = readLog(dir);
    const result = { emulator: "dosbox074", ...parseConsole(raw), raw, dosboxLog: log, shots: [], files: {} };
    for (const name of readFiles) result.files[name] = readCaseless(dir, name);
    result.wallMs = Date.now() - t0;
    return result;
  } finally {
    if (!keepDir) fs.rmSync(dir, { recursive: true, force: true });
  }
}

function spawnDosbox(conf, timeoutMs, seenSoFar) {
  return new Promise((resolve, reject) => {
    const env = { ...process.env, SDL_VIDEODRIVER: "dummy", SDL_AUDIODRIVER: "dummy" };
    const child = spawn("dosbox", ["-conf", conf, "-exit"], { env, stdio: ["ignore", "pipe", "pipe"] });
    let log = "";
    child.stdout.on("data", (d) => (log += d));
    child.stderr.on("data", (d) => (log += d));
    const timer = setTimeout(() => {
      child.kill("SIGKILL");
      reject(new Error(`timed out after ${timeoutMs} ms; seen so far:\n${seenSoFar()}`));
    }, timeoutMs);
    child.on("error", (e) => { clearTimeout(timer); reject(e); });
    child.on("exit", () => { clearTimeout(timer); resolve(log); });
  });
}

function readLog(dir) {
  const p = path.join(dir, LOG);
  return fs.existsSync(p) ? fs.readFileSync(p, "latin1") : "";
}

// DOS names are case-insensitive; the host directory is not.
function readCaseless(dir, name) {
  const hit = fs.readdirSync(dir).find((n) => n.toUpperCase() === name.toUpperCase());
  if (!hit) throw new Error(`the program wrote no ${name}`);
  return fs.readFileSync(path.join(dir, hit));
}

module.exports = { runDosbox074 };

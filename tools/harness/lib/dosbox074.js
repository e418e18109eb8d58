// dosbox074.js -- the same run in Debian's DOSBox 0.74, a second emulator
// independent of DOSBox-X; the program's output goes to a log on C:.  With
// no key script it runs headless (SDL dummy drivers) and the program must
// end by itself (e.g. /FRAMES:n); a key script runs it in a window on a
// private Xvfb display and types real key events into it (xwindow.js).
"use strict";
const fs = require("fs");
const os = require("os");
const path = require("path");
const { spawn } = require("child_process");
const { makeBatch, parseConsole, MARK_RUN } = require("./batch");
const { driveFor } = require("./files");
const { startXvfb, playX } = require("./xwindow");
const { onInterrupt } = require("./cli");
const { dosboxConf } = require("./dosboxconf");

const LOG = "RUNLOG.TXT";

async function runDosbox074(opts) {
  const { exe, args = "", cputype = "386", cycles = "fixed 3000",
    keys = [], timeoutMs = 90000, readFiles = [], keepDir = false } = opts;
  const t0 = Date.now();
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "raycastr-"));
  const x = keys.length ? await startXvfb() : null;
  try {
    for (const f of driveFor(opts)) {
      fs.mkdirSync(path.dirname(path.join(dir, f.path)), { recursive: true });
      fs.writeFileSync(path.join(dir, f.path), f.contents);
    }
    const program = path.basename(exe).toUpperCase();
    fs.writeFileSync(path.join(dir, "RUN.BAT"), makeBatch({ program, args, logFile: LOG }));
    // usescancodes=false: SDL's key symbols, not the X server's keycode table.
    fs.writeFileSync(path.join(dir, "dosbox.conf"), dosboxConf({ cputype, cycles, quiet: true, usescancodes: "false",
      autoexec: [`mount c "${dir}"`, "c:", "call RUN.BAT", "exit"] }));
    const what = { step: null, ended: false };   // the key script's wait, for the messages
    const seen = () => (what.step ? `the key script waited for ${what.step}; ` : "") + `seen so far:\n${readLog(dir)}`;
    const run = spawnDosbox(path.join(dir, "dosbox.conf"), timeoutMs, seen, x && x.display);
    run.done.then((log) => { what.output = log; }, () => {}).finally(() => { what.ended = true; });
    const played = x && playX(x.display, keys, () => readLog(dir), MARK_RUN, what).catch((e) => {
      run.kill();
      throw e;
    });
    const [log] = await Promise.all([run.done, played]);
    const raw = readLog(dir);
    const result = { emulator: "dosbox074", ...parseConsole(raw), raw, dosboxLog: log, shots: [], files: {} };
    for (const name of readFiles) result.files[name] = readCaseless(dir, name);
    result.wallMs = Date.now() - t0;
    return result;
  } finally {
    if (x) await x.stop();
    if (!keepDir) fs.rmSync(dir, { recursive: true, force: true });
  }
}

// {done: promise of DOSBox's own output, kill}; display: an X display to
// open the window on, or none for headless.
function spawnDosbox(conf, timeoutMs, seenSoFar, display) {
  const env = { ...process.env, SDL_AUDIODRIVER: "dummy" };
  if (display) { env.DISPLAY = display; delete env.SDL_VIDEODRIVER; } else env.SDL_VIDEODRIVER = "dummy";
  let child;
  const done = new Promise((resolve, reject) => {
    child = spawn("dosbox", ["-conf", conf, "-exit"], { env, stdio: ["ignore", "pipe", "pipe"] });
    const forget = onInterrupt(() => child.kill("SIGKILL"));  // DOSBox ends with this process
    child.on("exit", forget);
    let log = "";
    child.stdout.on("data", (d) => (log += d));
    child.stderr.on("data", (d) => (log += d));
    const timer = setTimeout(() => {
      child.kill("SIGKILL");
      reject(new Error(`timed out after ${timeoutMs} ms; ${seenSoFar()}`));
    }, timeoutMs);
    child.on("error", (e) => { clearTimeout(timer); reject(e); });
    child.on("exit", () => { clearTimeout(timer); resolve(log); });
  });
  return { done, kill: () => child.kill("SIGKILL") };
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

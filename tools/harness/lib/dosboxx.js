// dosboxx.js -- runs a program in DOSBox-X (wasm, npm "emulators" 8.4.2)
// inside this Node process, plays a key script, collects the console.
"use strict";
const path = require("path");
const { makeBatch, cleanText, parseConsole, MARK_RUN, MARK_END } = require("./batch");
const { driveFor } = require("./files");
const { keyCode, checkScript } = require("./keys");
const { dosboxConf } = require("./dosboxconf");

let emulators = null;
function loadEmulators() {
  if (emulators) return emulators;
  // screenshot() builds an ImageData, which Node lacks.
  global.ImageData ??= class { constructor(d, w, h) { this.data = d; this.width = w; this.height = h; } };
  const entry = require.resolve("emulators/dist/emulators.js");
  require(entry);
  emulators = global.emulators;
  emulators.pathPrefix = path.dirname(entry) + "/";
  return emulators;
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));


// DOSBox-X (wasm) now and then aborts by itself with a WebAssembly
// "unreachable" (seen in about one emu_hostile run of four, around a
// Ctrl-Break while DOS reads a file).  Such an abort is the emulator's, not
// the program's: the run is made once more, and a second abort is an error.
async function runDosboxX(opts) {
  try {
    return await runTrapped(opts);
  } catch (e) {
    if (!(e instanceof EmulatorAbort)) throw e;
    console.error(`harness: ${e.message}; running it once more`);
    return runTrapped(opts);
  }
}

class EmulatorAbort extends Error {}

// One run with the emulator's own aborts turned into an EmulatorAbort.
async function runTrapped(opts) {
  let abort;
  const aborted = new Promise((_, reject) => { abort = reject; });
  aborted.catch(() => {});
  const live = {};
  process.setUncaughtExceptionCaptureCallback((e) => {
    if (e instanceof WebAssembly.RuntimeError) return abort(new EmulatorAbort(`DOSBox-X aborted (${e.message})`));
    process.setUncaughtExceptionCaptureCallback(null); // anything else stays uncaught
    setImmediate(() => { throw e; });
  });
  try {
    return await Promise.race([runOnce(opts, live), aborted]);
  } catch (e) {
    if (e instanceof EmulatorAbort && live.ci) await Promise.race([live.ci.exit().catch(() => {}), sleep(3000)]);
    throw e;
  } finally {
    process.setUncaughtExceptionCaptureCallback(null);
  }
}

async function runOnce(opts, live) {
  const { exe, args = "", cputype = "386", cycles = "fixed 3000", machine = "svga_s3",
    keys = [], timeoutMs = 60000, readFiles = [], finalShot = false, then = [], before = [], fpu } = opts;
  checkScript(keys);
  const t0 = Date.now();
  const program = path.basename(exe).toUpperCase();
  const files = driveFor(opts);
  files.push({ path: "RUN.BAT", contents: Buffer.from(makeBatch({ program, args, then, before })) });
  const ci = await loadEmulators().dosboxXNode([
    ...files.map((f) => ({ path: f.path, contents: new Uint8Array(f.contents) })),
    { dosboxConf: dosboxConf({ cputype, cycles, machine, fpu, autoexec: ["mount c .", "c:", "RUN.BAT"] }), jsdosConf: { version: "8.4.2" } },
  ]);
  live.ci = ci;
  const run = new Session(ci, opts.onOutput);
  try {
    const played = run.started.then(() => run.play(keys));
    await withTimeout(played.then(() => run.ended), timeoutMs, () => run.partial());
    const result = { emulator: "dosbox-x", ...parseConsole(run.raw), raw: run.raw,
      shots: run.shots, frameSizes: run.frameSizes, files: {} };
    if (finalShot) result.shots.push(await run.shot("final"));
    for (const name of readFiles) result.files[name] = await readBack(ci, name);
    result.wallMs = Date.now() - t0;
    return result;
  } finally {
    await Promise.race([ci.exit().catch(() => {}), sleep(3000)]);
  }
}

// One emulator instance: its console so far, screenshots, video sizes seen.
class Session {
  constructor(ci, onOutput) {
    this.ci = ci;
    this.raw = "";
    this.shots = [];
    this.frameSizes = [];
    this.waiters = [];
    this.started = new Promise((resolve) => this.waitFor(MARK_RUN, resolve));
    this.ended = new Promise((resolve) => this.waitFor(MARK_END, resolve));
    ci.events().onStdout((m) => {
      this.raw += m;
      if (onOutput) onOutput(m);
      const pending = [];
      for (const w of this.waiters) (this.seen(w.text) ? w.resolve() : pending.push(w));
      this.waiters = pending;
    });
    ci.events().onFrameSize((w, h) => {
      this.frameSizes.push([w, h]);
      if (this.onVideo) this.onVideo(`${w}x${h}`);
    });
  }

  seen(text) { return cleanText(this.raw).includes(text); }

  waitFor(text, resolve) {
    if (this.seen(text)) resolve();
    else this.waiters.push({ text, resolve });
  }

  async shot(name) {
    const img = await this.ci.screenshot();
    return { name, width: img.width, height: img.height, data: img.data };
  }

  async play(script) {
    for (const s of script) {
      if ("press" in s) this.ci.sendKeyEvent(keyCode(s.press), true);
      else if ("release" in s) this.ci.sendKeyEvent(keyCode(s.release), false);
      else if ("hold" in s) await this.hold(keyCode(s.hold), s.ms ?? 100);
      else if ("wait" in s) await sleep(s.wait);
      else if ("waitFor" in s) await this.waitStep(s);
      else if ("waitVideo" in s) await this.waitVideo(s.waitVideo);
      else if ("waitFile" in s) await this.waitFile(s);
      else if ("mouse" in s) this.ci.sendMouseRelativeMotion(s.mouse[0], s.mouse[1]);
      else this.shots.push(await this.shot(s.shot));
    }
  }

  async hold(code, ms) {
    this.ci.sendKeyEvent(code, true);
    await sleep(ms);
    this.ci.sendKeyEvent(code, false);
  }

  waitStep({ waitFor, timeout }) {
    const seen = new Promise((resolve) => this.waitFor(waitFor, resolve));
    if (!timeout) return seen;
    return withTimeout(seen, timeout, () => `"${waitFor}" did not appear`);
  }

  // Resolves once the program has written the file (polled every 100 ms).
  async waitFile({ waitFile, timeout }) {
    const until = Date.now() + (timeout ?? 60000);
    for (;;) {
      try { await readBack(this.ci, waitFile); return; } catch { /* not yet */ }
      if (Date.now() > until) throw new Error(`${waitFile} did not appear`);
      await sleep(100);
    }
  }

  // Resolves once the screen has the size "WxH" (mode 13h: "640x400"), or
  // when the program has ended without it (the errorlevel marker: it exited
  // in text mode, e.g. refusing a /POV inside a wall); the rest of the script
  // then runs against the shell, and the result shows what the program said.
  waitVideo(size) {
    const now = this.frameSizes.at(-1);
    if (now && `${now[0]}x${now[1]}` === size) return Promise.resolve();
    return new Promise((resolve) => {
      const done = () => { this.onVideo = null; resolve(); };
      this.onVideo = (seen) => { if (seen === size) done(); };
      const poll = setInterval(() => {
        if (this.onVideo === null) clearInterval(poll);
        else if (/@@EL=\d+@@/.test(cleanText(this.raw))) { clearInterval(poll); done(); }
      }, 50);
    });
  }

  partial() { return cleanText(this.raw); }
}

async function readBack(ci, name) {
  for (const n of [name, name.toUpperCase()]) {
    try { return Buffer.from(await ci.fsReadFile(n)); } catch { /* try the DOS spelling */ }
  }
  throw new Error(`the program wrote no ${name}`);
}

function withTimeout(promise, ms, describe) {
  let timer;
  const expired = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new Error(`timed out after ${ms} ms; seen so far:\n${describe()}`)), ms);
  });
  return Promise.race([promise, expired]).finally(() => clearTimeout(timer));
}

module.exports = { runDosboxX, withTimeout };

// dosboxx.js -- runs a program in DOSBox-X (wasm, npm "emulators" 8.4.2)
// inside this Node process, plays a key script, collects the console.
"use strict";
const path = require("path");
const { makeBatch, cleanText, parseConsole, MARK_RUN, MARK_END } = require("./batch");
const { driveFor } = require("./files");
const { keyCode, checkScript, WAIT_BOUND_MS } = require("./keys");
const { dosboxConf } = require("./dosboxconf");
const { Picture } = require("./picture");
const { geometry } = require("./layout");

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
    keys = [], timeoutMs = 90000, readFiles = [], finalShot = false, then = [], before = [], fpu } = opts;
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
  const run = new Session(ci, opts.onOutput, () => opts.layout ?? geometry(exe));
  try {
    const played = run.started.then(() => run.play(keys));
    await withTimeout(played.then(() => run.ended), timeoutMs, () => run.where());
    const result = { emulator: "dosbox-x", ...parseConsole(run.raw), raw: run.raw,
      shots: run.shots, frameSizes: run.frameSizes, files: {} };
    // The final screenshot after two more pictures: the emulator shows the
    // batch's end (text mode, its cursor blinking) a refresh or two after
    // the program has left, sooner or later than the host sees the end.
    if (finalShot) {
      await run.frames({ why: "the final screenshot shows the screen after the batch's end" }, 2);
      result.shots.push(await run.shot("final"));
    }
    for (const name of readFiles) result.files[name] = await readBack(ci, name);
    result.wallMs = Date.now() - t0;
    return result;
  } finally {
    await Promise.race([ci.exit().catch(() => {}), sleep(3000)]);
  }
}

// One emulator instance: its console so far, screenshots, video sizes seen.
class Session {
  constructor(ci, onOutput, layout) {
    this.ci = ci;
    this.picture = new Picture(ci, layout);
    this.progress = [];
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
      this.advanced();
    });
    ci.events().onFrame((rgb) => {
      this.picture.frame(rgb);
      if (this.take) this.take(rgb);
      this.advanced();
    });
    ci.events().onFrameSize((w, h) => {
      this.frameSizes.push([w, h]);
      this.advanced();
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

  // The next picture the emulator sends, copied (RGBA) as it comes: the
  // screen at the end of one emulated refresh.  A screenshot asked for after
  // a picture can hold lines of the next refresh when the host is busy.
  async nextPicture(s) {
    let got = null;
    this.take = (rgb) => {
      const width = this.ci.width(), height = this.ci.height(), data = Buffer.alloc(width * height * 4, 255);
      for (let i = 0, o = 0; i < width * height * 3; i += 3, o += 4) {
        data[o] = rgb[i];
        data[o + 1] = rgb[i + 1];
        data[o + 2] = rgb[i + 2];
      }
      got = { name: s.picture, width, height, data };
      this.take = null;
    };
    await this.until(s, "the next picture from the emulator", () => got !== null || this.exited());
    if (got) this.shots.push(got);
  }

  async play(script) {
    for (const s of script) {
      this.step = s;
      if ("press" in s) this.ci.sendKeyEvent(keyCode(s.press), true);
      else if ("release" in s) this.ci.sendKeyEvent(keyCode(s.release), false);
      else if ("tap" in s) this.tap(keyCode(s.tap));
      else if ("chord" in s) await this.chord(s);
      else if ("hold" in s) await this.hold(s);
      else if ("wait" in s) await sleep(s.wait);
      else if ("waitFor" in s) await this.until(s, `"${s.waitFor}" in the console`, () => this.seen(s.waitFor));
      else if ("waitVideo" in s) await this.waitVideo(s);
      else if ("waitFile" in s) await this.waitFile(s);
      else if ("waitDrawn" in s) await this.until(s, "the first frame in the view", () => this.picture.drawn || this.exited());
      else if ("waitViews" in s) await this.views(s, s.waitViews);
      else if ("waitFaces" in s) await this.faces(s, s.waitFaces);
      else if ("waitFrames" in s) await this.frames(s, s.waitFrames);
      else if ("mouse" in s) this.ci.sendMouseRelativeMotion(s.mouse[0], s.mouse[1]);
      else if ("picture" in s) await this.nextPicture(s);
      else this.shots.push(await this.shot(s.shot));
    }
    this.step = null;
  }

  // Make then break: the emulator's keyboard queue keeps their order, so
  // the program's int 9 sees both however slowly the emulator runs.
  tap(code) {
    this.ci.sendKeyEvent(code, true);
    this.ci.sendKeyEvent(code, false);
  }

  // The keys pressed in order and held until the console shows s.shows,
  // released in reverse and pressed again after every new picture: a chord
  // that reached the BIOS just before the program hooked int 9 is flushed
  // there (its Ctrl make with it, which a repeat of the last key would not
  // bring back), and the program reads Ctrl as held.
  async chord(s) {
    const codes = s.chord.map(keyCode);
    const press = () => { for (const c of codes) this.ci.sendKeyEvent(c, true); };
    const release = () => { for (const c of [...codes].reverse()) this.ci.sendKeyEvent(c, false); };
    press();
    let frames = this.picture.frames;
    try {
      await this.until(s, `"${s.shows}" in the console`, () => {
        if (this.seen(s.shows)) return true;
        if (this.picture.frames !== frames) { frames = this.picture.frames; release(); press(); }
        return false;
      });
    } finally {
      release();
    }
  }

  // Held until the program showed it took effect: `views` changed pictures
  // in the view box, `faces` face frames (the face follows the game's
  // timer ticks: emulated time), or `shows` text in the console (a key the
  // program may first miss is repeated by the emulated keyboard's
  // typematic); `ms` is host time and only for keys whose effect does not
  // depend on how long they are held.
  async hold(s) {
    const code = keyCode(s.hold);
    this.ci.sendKeyEvent(code, true);
    try {
      if ("shows" in s) await this.until(s, `"${s.shows}" in the console`, () => this.seen(s.shows));
      else if ("views" in s) await this.views(s, s.views);
      else if ("faces" in s) await this.faces(s, s.faces);
      else await sleep(s.ms ?? 100);
    } finally {
      this.ci.sendKeyEvent(code, false);
    }
  }

  views(s, n) {
    const from = this.picture.views;
    return this.until(s, `${n} changed pictures in the view`, () => this.picture.views - from >= n,
      () => `${this.picture.views - from} so far`);
  }

  faces(s, n) {
    const from = this.picture.faces;
    return this.until(s, `${n} face frames (the game's ticks)`, () => this.picture.faces - from >= n,
      () => `${this.picture.faces - from} so far`);
  }

  frames(s, n) {
    const from = this.picture.frames;
    return this.until(s, `${n} new pictures from the emulator`, () => this.picture.frames - from >= n,
      () => `${this.picture.frames - from} so far`);
  }

  // Resolves once ok() holds, tested whenever the emulator made progress
  // (console output, a new picture) and every 100 ms (files).  The bound
  // (s.within, WAIT_BOUND_MS by default) is no guess at the emulator's
  // speed, only an end to a wait that would hang: its error says what the
  // step waited for, why (s.why), and what had been seen.
  until(s, what, ok, seen = () => "") {
    if (ok()) return Promise.resolve();
    const bound = s.within ?? WAIT_BOUND_MS;
    return new Promise((resolve, reject) => {
      const w = { ok, resolve: () => { clearInterval(w.poll); clearTimeout(w.timer); resolve(); } };
      w.poll = setInterval(() => this.advanced(), 100);
      w.timer = setTimeout(() => {
        clearInterval(w.poll);
        this.progress = this.progress.filter((x) => x !== w);
        reject(new Error(`waited ${bound} ms for ${what}${s.why ? ` (${s.why})` : ""}; saw ${[seen(), this.picture.describe()]
          .filter(Boolean).join(", ")}; console so far:\n${this.partial()}`));
      }, bound);
      this.progress.push(w);
    });
  }

  advanced() {
    const pending = [];
    for (const w of this.progress) (w.ok() ? w.resolve() : pending.push(w));
    this.progress = pending;
  }

  // Once the program has written the file (the emulated FS read back on
  // every poll).
  async waitFile(s) {
    let there = false;
    const look = () => readBack(this.ci, s.waitFile).then(() => { there = true; }, () => {});
    const poll = setInterval(look, 100);
    try {
      await this.until(s, `the file ${s.waitFile}`, () => there);
    } finally {
      clearInterval(poll);
    }
  }

  // Resolves once the screen has the size "WxH" (mode 13h: "640x400"), or
  // when the program has ended without it (the errorlevel marker: it exited
  // in text mode, e.g. refusing a /POV inside a wall); the rest of the script
  // then runs against the shell, and the result shows what the program said.
  waitVideo(s) {
    const size = () => { const now = this.frameSizes.at(-1); return now && `${now[0]}x${now[1]}`; };
    return this.until(s, `the screen at ${s.waitVideo}`, () => size() === s.waitVideo || this.exited(),
      () => `screen ${size() ?? "none yet"}`);
  }

  // The batch printed the program's errorlevel: the program has ended.
  exited() { return /@@EL=\d+@@/.test(cleanText(this.raw)); }

  partial() { return cleanText(this.raw); }

  // What a run that timed out was waiting for.
  where() {
    const at = this.step ? `the key step ${JSON.stringify(this.step)}`
      : this.seen(MARK_RUN) ? "the batch's end" : "the batch to start the program";
    return `waiting for ${at}; ${this.picture.describe()}; seen so far:\n${this.partial()}`;
  }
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
    timer = setTimeout(() => reject(new Error(`timed out after ${ms} ms ${describe()}`)), ms);
  });
  return Promise.race([promise, expired]).finally(() => clearTimeout(timer));
}

module.exports = { runDosboxX, withTimeout };

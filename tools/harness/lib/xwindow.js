// xwindow.js -- real key events for DOSBox 0.74: a private Xvfb display, the
// DOSBox window on it focused, and xdotool typing into it through XTEST, so
// the keys travel X server -> SDL -> DOSBox's keyboard -> int 9 like a
// user's.  Key steps use the names of keys.js.
"use strict";
const { spawn, spawnSync, execFileSync } = require("child_process");
const { onInterrupt } = require("./cli");

const KEYSYMS = {
  ESC: "Escape", ENTER: "Return", RIGHT: "Right", LEFT: "Left", DOWN: "Down", UP: "Up",
  F12: "F12", EQUAL: "equal", PLUS: "equal", "+": "equal", "=": "equal", MINUS: "minus", "-": "minus",
  SPACE: "space", TAB: "Tab", BACKSPACE: "BackSpace",
  KP_PLUS: "KP_Add", KP_MINUS: "KP_Subtract", KP_ENTER: "KP_Enter", KP_MULTIPLY: "KP_Multiply",
  KP_DIVIDE: "KP_Divide", ...Object.fromEntries(Array.from({ length: 10 }, (_, i) => [`KP_${i}`, `KP_${i}`])),
  ...Object.fromEntries(Array.from({ length: 11 }, (_, i) => [`F${i + 1}`, `F${i + 1}`])),
};

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

function keysym(k) {
  const name = String(k).toUpperCase();
  if (name in KEYSYMS) return KEYSYMS[name];
  if (/^[A-Z0-9]$/.test(name)) return name.toLowerCase();
  throw new Error(`no X key for ${k} (DOSBox 0.74 key steps take names, not codes)`);
}

// The tools a windowed run needs that are missing (empty: all there).
function missingTools() {
  return ["Xvfb", "xdotool"].filter((t) => spawnSync("sh", ["-c", `command -v ${t}`]).status !== 0);
}

// Starts Xvfb on the first free display (-displayfd reports its number)
// and returns once the display answers a client.
async function startXvfb() {
  const x = await spawnXvfb();
  const deadline = Date.now() + 60000;     // an end to a server that never answers, no speed guess
  while (spawnSync("xdotool", ["getdisplaygeometry"], { env: { ...process.env, DISPLAY: x.display } }).status !== 0) {
    if (Date.now() > deadline) { x.stop(); throw new Error(`Xvfb ${x.display} reported ready and never took a client`); }
    await sleep(100);
  }
  return x;
}

// -noreset: an X server resets when its last client leaves (the readiness
// probe's xdotool above, DOSBox at its exit) and refuses a client that
// connects meanwhile: DOSBox's "Couldn't open X11 display" (6 starts in 20
// beside two CPU-bound loops, `dosbox -c exit` in a loop on one display;
// 0 in 20 with -noreset) and xdotool's "Can't open display" for the key-up
// after the program has ended.
function spawnXvfb() {
  return new Promise((resolve, reject) => {
    const x = spawn("Xvfb", ["-displayfd", "3", "-screen", "0", "800x600x24", "-nolisten", "tcp", "-noreset"],
      { stdio: ["ignore", "ignore", "pipe", "pipe"] });
    let out = "", err = "";
    x.stderr.on("data", (d) => (err += d));
    x.stdio[3].on("data", (d) => {
      out += d;
      if (out.includes("\n")) resolve({ display: `:${out.trim()}`, stop });
    });
    const forget = onInterrupt(() => x.kill("SIGTERM"));     // the display ends with this process
    // Resolves once the server has gone, so the next one starts clean.
    const stop = () => new Promise((done) => {
      forget();
      if (x.exitCode !== null || x.signalCode !== null) return done();
      x.once("exit", done);
      x.kill("SIGTERM");
    });
    x.on("exit", (code) => { forget(); reject(new Error(`Xvfb exited (${code}): ${err}`)); });
  });
}

// Plays a key script into the DOSBox window on display once log() shows
// the batch started the program.  Steps: press, release, tap, hold (ms), wait,
// waitFor, waitVideo ("640x400": the window's size once the program set
// mode 13h).  Every wait is for the emulator's progress (its log, its
// window), with no limit of its own: the run's timeout (dosbox074.js) ends a
// run that makes none, and its message names the step waited for (what()).
async function playX(display, script, log, started, what) {
  const xdo = (...args) => execFileSync("xdotool", args, { env: { ...process.env, DISPLAY: display }, timeout: 60000 })
    .toString().trim();
  what.step = "the batch to start the program (its marker in the log)";
  await until(() => log().includes(started), what);
  what.step = "the DOSBox window";
  const win = xdo("search", "--sync", "--name", "DOSBox").split("\n")[0];
  xdo("windowfocus", "--sync", win);           // SDL takes keys only when focused
  for (const s of script) {
    what.step = JSON.stringify(s);
    if ("press" in s) xdo("keydown", keysym(s.press));
    else if ("release" in s) xdo("keyup", keysym(s.release));
    else if ("tap" in s) { xdo("keydown", keysym(s.tap)); xdo("keyup", keysym(s.tap)); }
    else if ("hold" in s) { xdo("keydown", keysym(s.hold)); await sleep(s.ms ?? 100); xdo("keyup", keysym(s.hold)); }
    else if ("wait" in s) await sleep(s.wait);
    else if ("waitFor" in s) await until(() => log().includes(s.waitFor), what);
    else if ("waitVideo" in s) await until(() => windowSize(xdo, win) === s.waitVideo, what);
    else throw new Error(`DOSBox 0.74 runs take no ${Object.keys(s)[0]} step`);
  }
  what.step = null;
}

// "WxH" of the window (DOSBox 0.74 sizes it to the video mode: 640x400 for
// mode 13h, 720x400 for text).
function windowSize(xdo, win) {
  const m = /Geometry: (\d+x\d+)/.exec(xdo("getwindowgeometry", win));
  return m ? m[1] : null;
}

// Polls ok() until it holds; DOSBox exiting first (what.ended) is an error.
async function until(ok, what) {
  while (!ok()) {
    if (what.ended) throw new Error(`DOSBox exited while the key script waited for ${what.step}; its output:\n${what.output ?? ""}`);
    await sleep(100);
  }
}

module.exports = { startXvfb, playX, missingTools, keysym };

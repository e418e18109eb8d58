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

// Starts Xvfb on the first free display (-displayfd reports its number).
function startXvfb() {
  return new Promise((resolve, reject) => {
    const x = spawn("Xvfb", ["-displayfd", "3", "-screen", "0", "800x600x24", "-nolisten", "tcp"],
      { stdio: ["ignore", "ignore", "pipe", "pipe"] });
    let out = "", err = "";
    x.stderr.on("data", (d) => (err += d));
    x.stdio[3].on("data", (d) => {
      out += d;
      if (out.includes("\n")) resolve({ display: `:${out.trim()}`, stop: () => { forget(); x.kill("SIGTERM"); } });
    });
    const forget = onInterrupt(() => x.kill("SIGTERM"));     // the display ends with this process
    x.on("exit", (code) => { forget(); reject(new Error(`Xvfb exited (${code}): ${err}`)); });
  });
}

// Plays a key script into the DOSBox window on display once log() shows
// the batch started the program.  Steps: press, release, hold, wait, waitFor.
async function playX(display, script, log, started) {
  const xdo = (...args) => execFileSync("xdotool", args, { env: { ...process.env, DISPLAY: display }, timeout: 15000 })
    .toString().trim();
  await until(() => log().includes(started), 60000, "the batch did not start the program");
  const win = xdo("search", "--sync", "--name", "DOSBox").split("\n")[0];
  xdo("windowfocus", "--sync", win);           // SDL takes keys only when focused
  for (const s of script) {
    if ("press" in s) xdo("keydown", keysym(s.press));
    else if ("release" in s) xdo("keyup", keysym(s.release));
    else if ("hold" in s) { xdo("keydown", keysym(s.hold)); await sleep(s.ms ?? 100); xdo("keyup", keysym(s.hold)); }
    else if ("wait" in s) await sleep(s.wait);
    else if ("waitFor" in s) await until(() => log().includes(s.waitFor), s.timeout ?? 30000, `"${s.waitFor}" did not appear`);
    else throw new Error(`DOSBox 0.74 runs take no ${Object.keys(s)[0]} step`);
  }
}

async function until(ok, ms, what) {
  for (const end = Date.now() + ms; !ok(); await sleep(100))
    if (Date.now() > end) throw new Error(what);
}

module.exports = { startXvfb, playX, missingTools, keysym };

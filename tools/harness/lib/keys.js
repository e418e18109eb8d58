// keys.js -- key scripts: a JSON array of steps played against a running
// emulator, starting when the batch is about to run the program.  Keys are
// GLFW codes or the names below.
//   {"press": K} {"release": K} {"tap": K} (press and release)
//   {"chord": [K, ...], "shows": "text"} (held until the text shows, pressed again after every picture)
//   {"hold": K, "views": N | "faces": N | "shows": "text" | "ms": N}
//   {"waitFor": "text"} {"waitFile": "NAME"} {"waitVideo": "640x400"}
//   {"waitDrawn": true} {"waitViews": N} {"waitFaces": N} {"waitFrames": N}
//   {"wait": N} (host milliseconds) {"shot": "name"} {"picture": "name"} (the next picture, as it came)
//   {"mouse": [dx, dy]} (DOSBox-X: the mouse moved by dx, dy, what its int 33h driver counts)
// Waits end on the emulator's progress (docs/harness.md, picture.js), each
// with "why": the reason its failure message gives, and "within": a bound
// in host milliseconds (WAIT_BOUND_MS), only so that a run that makes no
// progress fails instead of hanging.  "wait" and "hold" with "ms" are host
// time: only for pauses whose length cannot change the outcome.
"use strict";

// GLFW key codes (what the emulator takes).  "+" and PLUS are the main
// keyboard's =/+ key (EQUAL), "-" is MINUS; KP_PLUS, KP_MINUS, KP_ENTER and
// KP_0..KP_9 the keypad's.  Letters and digits by themselves (A, 7).
const KEY_CODES = {
  ESC: 256, ENTER: 257, TAB: 258, BACKSPACE: 259, RIGHT: 262, LEFT: 263, DOWN: 264, UP: 265,
  F1: 290, F2: 291, F3: 292, F4: 293, F5: 294, F6: 295, F7: 296, F8: 297, F9: 298, F10: 299,
  F11: 300, F12: 301, PAUSE: 284, EQUAL: 61, PLUS: 61, "+": 61, "=": 61, MINUS: 45, "-": 45, SPACE: 32,
  LSHIFT: 340, LCTRL: 341, LALT: 342, COMMA: 44, ",": 44, PERIOD: 46, ".": 46,
  KP_DIVIDE: 331, KP_MULTIPLY: 332, KP_MINUS: 333, KP_PLUS: 334, KP_ENTER: 335,
  ...Object.fromEntries(Array.from({ length: 10 }, (_, i) => [`KP_${i}`, 320 + i])),
};

function keyCode(k) {
  if (typeof k === "number") return k;
  const name = String(k).toUpperCase();
  if (name in KEY_CODES) return KEY_CODES[name];
  if (/^[A-Z0-9]$/.test(name)) return name.charCodeAt(0);
  throw new Error(`unknown key: ${k} (names: ${Object.keys(KEY_CODES).join(" ")}, A-Z, 0-9)`);
}

const STEP_KINDS = ["press", "release", "tap", "chord", "hold", "wait", "waitFor", "waitFile", "waitVideo", "waitDrawn",
  "waitViews", "waitFaces", "waitFrames", "shot", "picture", "mouse"];
const HOLD_UNTIL = ["views", "faces", "shows", "ms"];
const WAIT_BOUND_MS = 120000;

function checkScript(script) {
  if (!Array.isArray(script)) throw new Error("key script must be a JSON array");
  for (const step of script) {
    const kinds = STEP_KINDS.filter((k) => k in step);
    if (kinds.length !== 1) throw new Error(`bad key step: ${JSON.stringify(step)}`);
    if ("hold" in step && HOLD_UNTIL.filter((k) => k in step).length > 1)
      throw new Error(`a hold ends on one of ${HOLD_UNTIL.join(", ")}: ${JSON.stringify(step)}`);
    for (const k of ["press", "release", "tap", "hold"]) if (k in step) keyCode(step[k]);
    if ("chord" in step && !("shows" in step && Array.isArray(step.chord))) throw new Error(`a chord is a list of keys with "shows": ${JSON.stringify(step)}`);
    for (const k of step.chord ?? []) keyCode(k);
  }
  return script;
}

module.exports = { keyCode, checkScript, KEY_CODES, WAIT_BOUND_MS };

// keys.js -- key scripts: a JSON array of steps played against a running
// emulator, starting when the batch is about to run the program.  Keys are
// GLFW codes or the names below.
//   {"press": K} {"release": K} {"hold": K, "ms": N} {"wait": N}
//   {"waitFor": "text", "timeout": N} {"waitFile": "NAME", "timeout": N}
//   {"waitVideo": "640x400"} {"shot": "name"}
"use strict";

const KEY_CODES = {
  ESC: 256, ENTER: 257, RIGHT: 262, LEFT: 263, DOWN: 264, UP: 265, F12: 301,
  EQUAL: 61, MINUS: 45, SPACE: 32,
};

function keyCode(k) {
  if (typeof k === "number") return k;
  const name = String(k).toUpperCase();
  if (name in KEY_CODES) return KEY_CODES[name];
  if (/^[A-Z0-9]$/.test(name)) return name.charCodeAt(0);
  throw new Error(`unknown key: ${k}`);
}

const STEP_KINDS = ["press", "release", "hold", "wait", "waitFor", "waitFile", "waitVideo", "shot"];

function checkScript(script) {
  if (!Array.isArray(script)) throw new Error("key script must be a JSON array");
  for (const step of script) {
    const kinds = STEP_KINDS.filter((k) => k in step);
    if (kinds.length !== 1) throw new Error(`bad key step: ${JSON.stringify(step)}`);
    for (const k of ["press", "release", "hold"]) if (k in step) keyCode(step[k]);
  }
  return script;
}

module.exports = { keyCode, checkScript, KEY_CODES };

// refusal.js -- shared by the bad-input tests: run RAYCASTR on one bad case
// in DOSBox-X and assert that it refuses the way every error must.
"use strict";
const assert = require("node:assert/strict");
const fs = require("fs");
const path = require("path");
const { harness, paths } = require("./common");
const { withProbe, checkProbe } = require("./probe");
const { attack } = require("./observed");

// The shipped data file `name` as a Buffer.
function dataFile(name) { return fs.readFileSync(path.join(paths().data, name)); }

// One bad case: `args` to RAYCASTR, `files` put on C: first; `names` (a file
// or argument, as typed) and `why` (a RegExp) must both be in the message.
// Asserts one line, errorlevel `level` (or any non-zero), the shell going on,
// text mode on the final screen and mode 13h never set, and (probe.js) the
// vectors, BIOS keyboard flags and buffer and video mode after the run as
// they were before it.
function expectRefusal({ label, args, files = [], names, why, level, opts = {} }) {
  return attack(label, args, async (run) => {
    const r = await run(withProbe({ ...paths(), args, files, cycles: "fixed 50000", timeoutMs: 90000,
      finalShot: true, ...opts }));
    checkProbe((ok, msg) => assert.ok(ok, msg), label, r);
    const line = r.lines[0] ?? "";
    const shot = r.shots.at(-1);
    assert.ok(r.lines.length === 1 && line.includes(names) && why.test(line),
      `${label}: one line naming ${names} and /${why.source}/: ${JSON.stringify(r.lines)}`);
    assert.ok(level === undefined ? r.errorlevel > 0 : r.errorlevel === level,
      `${label}: errorlevel ${r.errorlevel} ${level === undefined ? "non-zero" : `= ${level}`}`);
    assert.ok(r.shellContinued, `${label}: the shell ran the next command`);
    assert.ok(shot.width === 720 && !r.frameSizes.some(([w, h]) => w === 640 && h === 400),
      `${label}: text mode (${shot.width}x${shot.height}), mode 13h never set`);
    return r;
  });
}

// KEY.COM: prints "KEY?", reads one key through int 16h, prints "GOT:" and it.
//   mov ah,9 / mov dx,prompt / int 21h / xor ah,ah / int 16h / mov [got+4],al
//   mov ah,9 / mov dx,got / int 21h / mov ax,4C00h / int 21h
//   prompt db "KEY?",13,10,"$" / got db "GOT:?",13,10,"$"
const KEY_COM = Buffer.from("b409ba1a01cd2130e4cd16a22501b409ba2101cd21b8004ccd21" +
  "4b45593f0d0a24474f543a3f0d0a24", "hex");

// `before`: key steps played while RAYCASTR runs (e.g. Ctrl-Break).
function keyAfter(label, args, level, before = []) {
  return attack(label, args, async (run) => {
    const r = await run({ ...paths(), args, cycles: "fixed 50000", timeoutMs: 90000, finalShot: true,
      files: [{ path: "KEY.COM", contents: KEY_COM }], then: ["KEY.COM"],
      keys: [...before, { waitFor: "KEY?", why: "KEY.COM runs after RAYCASTR" }, { tap: "K" }] });
    const shot = r.shots.at(-1);
    assert.equal(r.errorlevel, level, `${label}: errorlevel ${r.errorlevel} = ${level}`);
    assert.ok(harness.cleanText(r.raw).includes("GOT:k"), `${label}: a key typed afterwards reached int 16h`);
    assert.ok(shot.width === 720, `${label}: text mode at the end (${shot.width}x${shot.height})`);
    return r;
  });
}

module.exports = { dataFile, expectRefusal, keyAfter, KEY_COM };

// refusal.js -- shared by the bad-input tests: run RAYCASTR on one bad case
// in DOSBox-X and check that it refuses the way every error must.
"use strict";
const fs = require("fs");
const path = require("path");
const { harness, paths } = require("./common");

// The shipped data file `name` as a Buffer.
function dataFile(name) { return fs.readFileSync(path.join(paths().data, name)); }

// One bad case: `args` to RAYCASTR, `files` put on C: first; `names` (a file
// or argument, as typed) and `why` (a RegExp) must both be in the message.
// Checks one line, errorlevel `level` (or any non-zero), the shell going on,
// text mode on the final screen and mode 13h never set.
async function expectRefusal(check, { label, args, files = [], names, why, level, opts = {} }) {
  const r = await harness.run({ ...paths(), args, files, cycles: "fixed 50000", timeoutMs: 30000,
    finalShot: true, ...opts });
  const line = r.lines[0] ?? "";
  const shot = r.shots.at(-1);
  check(r.lines.length === 1 && line.includes(names) && why.test(line),
    `${label}: one line naming ${names} and /${why.source}/: ${JSON.stringify(r.lines)}`);
  check(level === undefined ? r.errorlevel > 0 : r.errorlevel === level,
    `${label}: errorlevel ${r.errorlevel} ${level === undefined ? "non-zero" : `= ${level}`}`);
  check(r.shellContinued, `${label}: the shell ran the next command`);
  check(shot.width === 720 && !r.frameSizes.some(([w, h]) => w === 640 && h === 400),
    `${label}: text mode (${shot.width}x${shot.height}), mode 13h never set`);
  return r;
}

module.exports = { dataFile, expectRefusal };

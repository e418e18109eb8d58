// badinput.js -- malformed scene files: each one is refused with a one-line
// message naming the file (and line) and what is wrong, a non-zero
// errorlevel, text mode kept and the shell going on.  A map that is not
// enclosed is not an error: its /SHOT renders.
// ctest: timeout 270
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { harness, paths } = require("./common");
const { dataFile, expectRefusal } = require("./refusal");

const FIG1 = dataFile("FIG1.SCN").toString("latin1").split("\n");   // LF line ends
const MAP = FIG1.indexOf("map") + 1;                                // first map line

// FIG1 with `edit(lines)` applied, as C:\DATA\NAME.
function scene(name, edit) {
  const lines = [...FIG1];
  edit(lines);
  return { path: `DATA/${name}`, contents: Buffer.from(lines.join("\n"), "latin1") };
}
const setCell = (lines, row, col, c) => {
  const r = lines[MAP + row];
  lines[MAP + row] = r.slice(0, col) + c + r.slice(col + 1);
};
const before = (lines, text) => lines.splice(MAP - 1, 0, text);

const CASES = [
  { label: "scene missing", name: "NOSUCH.SCN", why: /: file not found$/ },
  { label: "scene empty", file: { path: "DATA/EMPTY.SCN", contents: Buffer.alloc(0) }, why: /: empty file$/ },
  { label: "scene truncated in the map", file: scene("TRUNC.SCN", (l) => l.splice(MAP + 10)),
    why: /:23: map has 10 lines, needs 64$/ },
  { label: "map line too long", file: scene("LONGROW.SCN", (l) => { l[MAP + 3] += "1"; }),
    why: /:17: map line has 65 cells, needs 64$/ },
  { label: "map line too short", file: scene("SHORTROW.SCN", (l) => { l[MAP + 3] = l[MAP + 3].slice(1); }),
    why: /:17: map line has 63 cells, needs 64$/ },
  { label: "line over 200 characters", file: scene("LONGLINE.SCN", (l) => before(l, `# ${"x".repeat(199)}`)),
    why: /:13: line longer than 200 characters$/ },
  { label: "unknown cell", file: scene("BADCELL.SCN", (l) => setCell(l, 2, 3, "x")),
    why: /:16: unknown cell 'x' in column 4$/ },
  { label: "unknown keyword", file: scene("BADKEY.SCN", (l) => before(l, "gravity 9")),
    why: /:13: unknown keyword 'gravity'$/ },
  { label: "start inside a wall", file: scene("INWALL.SCN", (l) => before(l, "start 10 10 0")),
    why: /:13: start \(10,10\) is inside a wall$/ },
  { label: "start outside the map", file: scene("OUTSIDE.SCN", (l) => before(l, "start 5000 96 0")),
    why: /:13: start \(5000,96\) outside the map$/ },
  { label: "texture file missing", file: scene("NOTEX.SCN", (l) => before(l, "texture 2 NOFILE.PCX")),
    names: "DATA\\NOFILE.PCX", why: /: file not found$/ },
];

// FIG1 with row 1 open from edge to edge: rays leave the map east and west.
const OPEN = scene("OPEN.SCN", (l) => { l[MAP + 1] = ".".repeat(64); });

test("badinput", async (t) => {
  for (const c of CASES) {
    const name = c.file ? c.file.path.slice(5) : c.name;
    await t.test(c.label, () => expectRefusal({ label: c.label, args: `DATA\\${name}`, files: c.file ? [c.file] : [],
      names: c.names ?? `DATA\\${name}`, why: c.why }));
  }
  await t.test("open map", async () => {
    const r = await harness.run({ ...paths(), args: "DATA\\OPEN.SCN /POV:96,96,0 /SHOT:OPEN.PCX", files: [OPEN],
      cycles: "fixed 50000", timeoutMs: 90000, readFiles: ["OPEN.PCX"] });
    assert.ok(r.errorlevel === 0 && r.lines.length === 0, `open map: /SHOT errorlevel ${r.errorlevel}, ${JSON.stringify(r.lines)}`);
    assert.ok(r.files["OPEN.PCX"].length > 128, `open map: OPEN.PCX written (${r.files["OPEN.PCX"].length} bytes)`);
  });
});

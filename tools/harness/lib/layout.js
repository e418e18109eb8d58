// layout.js -- the screen geometry of a DOS build, as tools/layout prints it
// from the C++ headers (base/config.h) beside the asm's layout.inc:
// build/dos/<EXE>.obj/layout.json.  Tests and tools take the view's and the
// face box's place from here and retype none of those numbers.
//   geometry(exe) -> { screen: {w, h}, view: {x, y, w, h}, face: {x, y, w, h} }
//   exe: the built EXE (build/RAYCASTR.EXE); its layout.json is under build/dos/.
"use strict";
const fs = require("fs");
const path = require("path");

function layoutFile(exe) {
  return path.join(path.dirname(exe), "dos", `${path.basename(exe).toUpperCase()}.obj`, "layout.json");
}

function geometry(exe) {
  const file = layoutFile(exe);
  if (!fs.existsSync(file)) throw new Error(`no ${file} (tools/layout writes it when ${path.basename(exe)} is built)`);
  const g = JSON.parse(fs.readFileSync(file, "utf8"));
  const box = (k) => ({ x: g[`${k}_X`], y: g[`${k}_Y`], w: g[`${k}_W`], h: g[`${k}_H`] });
  return { screen: { w: g.SCREEN_W, h: g.SCREEN_H }, view: box("VIEW"), face: box("FACE") };
}

module.exports = { geometry, layoutFile };

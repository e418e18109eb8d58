// walk.js -- DOSBox-X: held arrow keys reach the int 9 handler and move the
// view.  From the demo maze's start (224,288) facing east down the north
// corridor: UP moves east, LEFT turns toward north (angles decrease), and
// ESC reports the changed position.  Movement is per timer tick, so the
// cycles setting changes only how fast the scene loads.
"use strict";
const { harness, paths, test, checkReport } = require("./common");

test("walk", async (check) => {
  const r = await harness.run({
    ...paths(), cycles: "fixed 20000", timeoutMs: 60000, finalShot: true,
    keys: [{ wait: 4000 }, { shot: "start" }, { hold: "UP", ms: 1500 }, { hold: "LEFT", ms: 600 },
      { wait: 500 }, { shot: "moved" }, { hold: "ESC", ms: 150 }],
  });
  checkReport(check, r.lines);
  const pos = /^Position: (\d+) (\d+) (\d+\.\d\d)$/.exec(r.lines[6] ?? "");
  check(pos !== null, `position line: ${r.lines[6]}`);
  if (pos) {
    const [x, y, deg] = [+pos[1], +pos[2], +pos[3]];
    check(x > 224 + 64, `moved east along the view: x ${x} > 288`);
    check(y === 288, `stayed on the corridor's line: y ${y} = 288`);
    check(deg > 270 && deg < 360, `turned left (toward north): ${deg} degrees`);
  }
  const [start, moved] = r.shots;
  check(start && moved && !Buffer.from(start.data).equals(Buffer.from(moved.data)), "the view changed on screen");
  check(r.errorlevel === 0, `errorlevel ${r.errorlevel} = 0`);
  check(r.shellContinued, "the shell ran the next command");
});

// f12.js -- F12 in the running program saves the screen as the next free
// RAYSHnnn.PCX, as DOS games did: twice, so RAYSH000 and RAYSH001; both equal
// raycastr-host's /SHOT of the position the report gives (the face box aside:
// it follows the timer, /SHOT draws its first frame).
// ctest: timeout 120
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const fs = require("fs");
const os = require("os");
const path = require("path");
const { execFileSync } = require("child_process");
const { geometry } = require("../../tools/harness/lib/layout");
const { harness, paths, positionLine, DRAWN } = require("./common");
const { inBox } = require("../../tools/harness/lib/screen");

const ROOT = path.join(__dirname, "../..");

// DOSBox-X takes F12 for its own shortcuts (F12+F, F12+C) and gives it to
// the machine when it is released alone, not when the press and release
// come in one go: the release waits for a picture after the press.
const f12 = (file) => [{ press: "F12" }, { waitFrames: 1, why: "DOSBox-X saw F12 down" }, { release: "F12" },
  { waitFile: file, why: `F12 saved the screen as ${file}` }];

test("f12", async (t) => {
  const r = await harness.run({
    ...paths(), cycles: "fixed 20000", timeoutMs: 90000, readFiles: ["RAYSH000.PCX", "RAYSH001.PCX"],
    keys: [DRAWN, ...f12("RAYSH000.PCX"), ...f12("RAYSH001.PCX"), { tap: "ESC" }],
  });
  assert.equal(r.errorlevel, 0, `errorlevel ${r.errorlevel} = 0`);
  const m = /^Position: (\d+) (\d+) (\d+\.\d\d)$/.exec(positionLine(r.lines));
  assert.ok(m !== null, `position ${JSON.stringify(positionLine(r.lines))}`);
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "f12-"));
  execFileSync(path.join(path.dirname(path.resolve(paths().exe)), "raycastr-host"),
    ["data/DEMO.SCN", `/POV:${m[1]},${m[2]},${m[3]}`, `/SHOT:${path.join(dir, "H.PCX")}`], { cwd: ROOT });
  const want = harness.decodePcx(fs.readFileSync(path.join(dir, "H.PCX")));
  const { screen, face: box } = geometry(paths().exe), face = inBox(screen.w, 1, box);
  for (const name of ["RAYSH000.PCX", "RAYSH001.PCX"])
    await t.test(name, () => {
      const buf = r.files[name];
      assert.ok(Boolean(buf), `${name} written`);
      const got = harness.decodePcx(buf);
      const differ = want.indices.filter((v, i) => v !== got.indices[i] && !face(i)).length;
      assert.ok(got.width === 320 && got.height === 200 && differ === 0, `${name} equals the host render (${differ} pixels differ)`);
      assert.ok(Buffer.from(got.palette).equals(Buffer.from(want.palette)), `${name} carries the palette`);
    });
});

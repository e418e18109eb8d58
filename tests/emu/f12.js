// f12.js -- F12 in the running program saves the screen as the next free
// RAYSHnnn.PCX, as DOS games did: twice, so RAYSH000 and RAYSH001; both equal
// raycastr-host's /SHOT of the position the report gives (the face box aside:
// it follows the timer, /SHOT draws its first frame).
// ctest: timeout 60
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const fs = require("fs");
const os = require("os");
const path = require("path");
const { execFileSync } = require("child_process");
const { geometry } = require("../../tools/harness/lib/layout");
const { harness, paths } = require("./common");
const { inBox } = require("../../tools/harness/lib/screen");

const ROOT = path.join(__dirname, "../..");

test("f12", async (t) => {
  const r = await harness.run({
    ...paths(), cycles: "fixed 20000", timeoutMs: 60000, readFiles: ["RAYSH000.PCX", "RAYSH001.PCX"],
    keys: [{ waitVideo: "640x400" }, { wait: 1000 }, { hold: "F12", ms: 100 }, { wait: 500 },
      { hold: "F12", ms: 100 }, { wait: 500 }, { hold: "ESC", ms: 150 }],
  });
  assert.equal(r.errorlevel, 0, `errorlevel ${r.errorlevel} = 0`);
  const m = /^Position: (\d+) (\d+) (\d+\.\d\d)$/.exec(r.lines[6] ?? "");
  assert.ok(m !== null, `position ${JSON.stringify(r.lines[6])}`);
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

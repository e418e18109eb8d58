// screenshot.js -- DOSBox-X's RGB screen equals the committed host render:
// RAYCASTR started with no arguments shows DEMO.SCN from its start, the POV
// of tests/golden/demo_start.pcx; the screenshot after the first frames
// must be that frame doubled to 640x400 in the DAC's colours (screen.js),
// pixel for pixel.  Only the face box is left out: it animates with the
// timer (a new frame every 9 ticks) while /SHOT always draws the first.
// A mismatch writes expected/actual/diff PNGs and a page under OUT_DIR.
//   node screenshot.js RAYCASTR.EXE DATA_DIR OUT_DIR
// ctest: timeout 120 args EXE DATA SCREEN_DIFF
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const fs = require("fs");
const path = require("path");
const { harness, paths, DRAWN } = require("./common");
const { screenOf, inBox } = require("../../tools/harness/lib/screen");
const { writeDiffPage, diffImage } = require("../../tools/harness/lib/diffpage");
const { geometry } = require("../../tools/harness/lib/layout");

const ROOT = path.join(__dirname, "../..");
const GOLDEN = path.join(ROOT, "tests/golden/demo_start.pcx");


test("screenshot", async () => {
  const out = process.argv[4] ?? path.join(ROOT, "build/screen-diff");
  const r = await harness.run({
    ...paths(), cycles: "fixed 20000", timeoutMs: 90000,
    keys: [DRAWN, { waitFaces: 1, why: "a frame of the running program, the palette long set" }, { shot: "start" },
      { tap: "ESC" }],
  });
  const want = screenOf(harness.decodePcx(fs.readFileSync(GOLDEN)));
  const got = r.shots[0];
  assert.ok(got.width === want.width && got.height === want.height, `screen ${got.width}x${got.height} = ${want.width}x${want.height}`);
  const ignored = inBox(want.width, 2, geometry(paths().exe).face);
  const { pixels } = diffImage(want, got, undefined, ignored);
  const where = pixels ? `; see ${writeDiffPage(out, "demo_start", want, got, { ignored }).page}` : "";
  assert.equal(pixels, 0, `screen equals demo_start.pcx doubled, face box aside: ${pixels} pixels differ${where}`);
  assert.equal(r.errorlevel, 0, `errorlevel ${r.errorlevel} = 0`);
});

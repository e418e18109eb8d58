// readme.js -- the README's raycastr-run example, run as printed (from the
// top of the tree, build/ as tools/dev.sh makes it): it must wait for the
// program, shoot the game's screen (not the DOSBox banner or black) and end
// with the report and errorlevel 0.
// ctest: timeout 150
"use strict";
const fs = require("fs");
const path = require("path");
const { execSync } = require("child_process");
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { harness, paths } = require("./common");

const ROOT = path.resolve(__dirname, "../..");

test("readme", async () => {
  const check = (ok, msg) => assert.ok(ok, msg);
  paths();
  const readme = fs.readFileSync(path.join(ROOT, "README.md"), "utf8");
  const m = /```\n(node tools\/harness\/bin\/raycastr-run\.js[^`]*?)```/.exec(readme);
  check(m !== null, "README has the raycastr-run example");
  if (!m) return;
  const cmd = m[1].replace(/\\\n\s*/g, " ").trim();
  fs.rmSync(path.join(ROOT, "frame.png"), { force: true });
  const out = execSync(cmd, { cwd: ROOT, encoding: "utf8", timeout: 120000 });
  check(/errorlevel: 0/.test(out) && /Frame rate:/.test(out), `runs to the report: ${JSON.stringify(out.split("\n").slice(0, 4))}`);
  const png = path.join(ROOT, "frame.png");
  check(fs.existsSync(png), "frame.png written");
  if (fs.existsSync(png)) {
    const img = harness.decodePng(fs.readFileSync(png));
    const colours = new Set();
    for (let i = 0; i < img.data.length; i += 4 * 97) colours.add(img.data.readUInt32LE?.(i) ?? (img.data[i] << 16 | img.data[i + 1] << 8 | img.data[i + 2]));
    check(img.width === 640 && img.height === 400 && colours.size > 20, `frame.png is the game's 640x400 screen (${img.width}x${img.height}, ${colours.size} colours)`);
    fs.rmSync(png);
  }
});

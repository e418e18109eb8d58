#!/usr/bin/env node
// pcx2png IN.PCX OUT.PNG -- converts an 8-bit paletted PCX (e.g. a /SHOT
// frame) to PNG.
"use strict";
const fs = require("fs");
const { pcxToPng } = require("../lib/image");
const cli = require("../lib/cli");

const USAGE = `usage: node tools/harness/bin/pcx2png.js IN.PCX OUT.PNG
Converts an 8-bit paletted PCX (a /SHOT frame, an F12 screen) to PNG.`;
const { positionals: [input, output] } = cli.parse(USAGE, { positionals: [2, 2] });
try {
  fs.writeFileSync(output, pcxToPng(fs.readFileSync(input)));
} catch (e) {
  console.error(`pcx2png: ${e.message}`);
  process.exit(1);
}

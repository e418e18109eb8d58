#!/usr/bin/env node
// pcx2png IN.PCX OUT.PNG -- converts an 8-bit paletted PCX (e.g. a /SHOT
// frame) to PNG.
"use strict";
const fs = require("fs");
const { pcxToPng } = require("../lib/image");

const [input, output] = process.argv.slice(2);
if (!input || !output) { console.error("usage: pcx2png IN.PCX OUT.PNG"); process.exit(2); }
fs.writeFileSync(output, pcxToPng(fs.readFileSync(input)));

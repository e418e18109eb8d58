// diffpage.js -- image comparison reports: expected, actual and difference
// PNGs plus an HTML page showing them side by side.  Images are
// {width, height, data: RGBA}.
"use strict";
const fs = require("fs");
const path = require("path");
const { encodePng } = require("./image");

const rgbaSame = (a, b) => (i) =>
  a.data[i * 4] === b.data[i * 4] && a.data[i * 4 + 1] === b.data[i * 4 + 1] && a.data[i * 4 + 2] === b.data[i * 4 + 2];

// Differing pixels (same(i) false) in red over a dimmed expected image;
// ignored(i) pixels are left out of the count and shown in dim blue.
function diffImage(a, b, same = rgbaSame(a, b), ignored = () => false) {
  const data = new Uint8Array(a.data.length);
  let pixels = 0;
  for (let i = 0; i < a.width * a.height; i++) {
    const skip = ignored(i), bad = !skip && !same(i);
    pixels += bad;
    for (let c = 0; c < 3; c++)
      data[i * 4 + c] = skip ? (c === 2 ? 96 : 0) : bad ? (c === 0 ? 255 : 0) : a.data[i * 4 + c] >> 2;
    data[i * 4 + 3] = 255;
  }
  return { image: { width: a.width, height: a.height, data }, pixels };
}

// Writes NAME.expected/.actual/.diff.png and NAME.html under outDir; returns
// {page, pixels}.  Images of different sizes get no difference image.
function writeDiffPage(outDir, name, expected, actual, { same, ignored } = {}) {
  fs.mkdirSync(outDir, { recursive: true });
  const sized = expected.width === actual.width && expected.height === actual.height;
  const d = sized ? diffImage(expected, actual, same, ignored) : { image: null, pixels: "all" };
  fs.writeFileSync(path.join(outDir, `${name}.expected.png`), encodePng(expected));
  fs.writeFileSync(path.join(outDir, `${name}.actual.png`), encodePng(actual));
  if (d.image) fs.writeFileSync(path.join(outDir, `${name}.diff.png`), encodePng(d.image));
  const page = path.join(outDir, `${name}.html`);
  fs.writeFileSync(page, `<!doctype html><title>${name}</title><h1>${name}: ${d.pixels} pixels differ</h1>
<table><tr><th>expected<th>actual<th>difference</tr><tr>${["expected", "actual", "diff"]
    .map((k) => `<td><img width=640 src="${name}.${k}.png">`).join("")}</tr></table>`);
  return { page, pixels: d.pixels };
}

module.exports = { diffImage, writeDiffPage };

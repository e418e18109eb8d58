// screen.js -- the RGB screen DOSBox-X shows for a 320x200 mode 13h frame:
// every pixel doubled both ways (640x400), every colour as the VGA DAC
// holds it.  The program loads a palette value v as 6 bits (v >> 2) and
// DOSBox-X widens d = v >> 2 to 8 by repeating its top bits,
// (d << 2) | (d >> 4), so 0 -> 0 and 63 -> 255.
"use strict";

const dac8 = (v) => { const d = v >> 2; return (d << 2) | (d >> 4); };

// frame: a decoded PCX ({width, height, indices, palette}).
function screenOf(frame, scale = 2) {
  const width = frame.width * scale, height = frame.height * scale;
  const data = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++) {
      const c = frame.indices[Math.floor(y / scale) * frame.width + Math.floor(x / scale)];
      const o = (y * width + x) * 4;
      for (let k = 0; k < 3; k++) data[o + k] = dac8(frame.palette[c * 3 + k]);
      data[o + 3] = 255;
    }
  return { width, height, data };
}

// Pixel-index predicate: inside box {x, y, w, h} given in frame pixels.
function inBox(width, scale, box) {
  return (i) => {
    const x = (i % width) / scale, y = Math.floor(i / width) / scale;
    return x >= box.x && x < box.x + box.w && y >= box.y && y < box.y + box.h;
  };
}

module.exports = { dac8, screenOf, inBox };

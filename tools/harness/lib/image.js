// image.js -- PNG output (pngjs) and a decoder for 8-bit paletted PCX, the
// format RAYCASTR writes with /SHOT.
"use strict";
const { PNG } = require("pngjs");

// {width, height, data: RGBA bytes} -> PNG file contents.
function encodePng({ width, height, data }) {
  const png = new PNG({ width, height });
  Buffer.from(data.buffer, data.byteOffset, width * height * 4).copy(png.data);
  return PNG.sync.write(png);
}

function decodePng(buf) {
  const png = PNG.sync.read(buf);
  return { width: png.width, height: png.height, data: png.data };
}

// ZSoft PCX, version 5, 1 plane of 8 bits, RLE, 256-colour palette at the
// end (0x0C then 768 bytes).  Returns indices, palette and RGBA pixels.
function decodePcx(buf) {
  if (buf.length < 128 + 769 || buf[0] !== 0x0a || buf[2] !== 1)
    throw new Error("not an RLE PCX file");
  if (buf[3] !== 8 || buf[65] !== 1) throw new Error("PCX is not 8-bit single-plane");
  const width = buf.readUInt16LE(8) - buf.readUInt16LE(4) + 1;
  const height = buf.readUInt16LE(10) - buf.readUInt16LE(6) + 1;
  const stride = buf.readUInt16LE(66);
  const palAt = buf.length - 769;
  if (buf[palAt] !== 0x0c) throw new Error("PCX has no 256-colour palette");
  const rows = unpackRle(buf.subarray(128, palAt), stride * height);
  const indices = new Uint8Array(width * height);
  for (let y = 0; y < height; y++)
    indices.set(rows.subarray(y * stride, y * stride + width), y * width);
  const palette = buf.subarray(palAt + 1, palAt + 769);
  return { width, height, indices, palette, data: toRgba(indices, palette) };
}

function unpackRle(src, size) {
  const out = new Uint8Array(size);
  let i = 0, o = 0;
  while (o < size) {
    if (i >= src.length) throw new Error("PCX image data is truncated");
    let b = src[i++], run = 1;
    if ((b & 0xc0) === 0xc0) { run = b & 0x3f; b = src[i++]; }
    out.fill(b, o, Math.min(o + run, size));
    o += run;
  }
  return out;
}

function toRgba(indices, palette) {
  const rgba = new Uint8Array(indices.length * 4);
  indices.forEach((c, p) => {
    rgba.set(palette.subarray(c * 3, c * 3 + 3), p * 4);
    rgba[p * 4 + 3] = 255;
  });
  return rgba;
}

const pcxToPng = (buf) => encodePng(decodePcx(buf));

module.exports = { encodePng, decodePng, decodePcx, pcxToPng };

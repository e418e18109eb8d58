// mzheader.js -- RAYCASTR.EXE's MZ header against the file and the linker
// map: a small-model EXE with no relocations, CS:IP = 0:0, the stack inside
// what DOS allocates, and minalloc covering bss + stack.
//   node mzheader.js RAYCASTR.EXE RAYCASTR.EXE.map
// ctest: timeout 30 args EXE MAP
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const fs = require("fs");

const FIELDS = ["e_magic", "e_cblp", "e_cp", "e_crlc", "e_cparhdr", "e_minalloc",
  "e_maxalloc", "e_ss", "e_sp", "e_csum", "e_ip", "e_cs", "e_lfarlc", "e_ovno"];

function header(buf) {
  return Object.fromEntries(FIELDS.map((f, i) => [f, buf.readUInt16LE(i * 2)]));
}

// `0x... __name = ...` assignments from a GNU ld map.
function mapSymbols(text) {
  const syms = {};
  for (const m of text.matchAll(/^\s*0x([0-9a-f]+)\s+(__\w+) = /gm)) syms[m[2]] = parseInt(m[1], 16);
  return syms;
}

test("mzheader", () => {
  const [exe, map] = process.argv.slice(2);
  const buf = fs.readFileSync(exe);
  const h = header(buf);
  const sym = mapSymbols(fs.readFileSync(map, "utf8"));
  const need = ["__stack_top", "__data_size", "__text_size", "__code_size", "__variants_paras"];
  assert.ok(need.every((n) => n in sym), `map defines ${need.join(" ")}`);
  assert.ok(h.e_magic === 0x5a4d, "signature MZ");
  assert.ok(h.e_cp === Math.ceil(buf.length / 512) && h.e_cblp === buf.length % 512,
    `e_cp ${h.e_cp} / e_cblp ${h.e_cblp} match the file size ${buf.length}`);
  assert.ok(h.e_crlc === 0, "no relocations");
  assert.ok(h.e_cparhdr === 2, "header is 2 paragraphs");
  assert.ok(h.e_ip === 0 && h.e_cs === 0, `entry CS:IP = ${h.e_cs}:${h.e_ip} is 0:0`);
  const image = buf.length - h.e_cparhdr * 16;
  assert.ok(image === sym.__code_size + sym.__data_size, `load image ${image} = code (.text, .variants) + data`);
  assert.ok(sym.__variants_paras * 16 === sym.__text_size, "the variants segment starts right after .text");
  assert.ok(h.e_ss * 16 === sym.__code_size, `SS ${h.e_ss} is the paragraph after the code`);
  assert.ok(h.e_sp === sym.__stack_top, `SP ${h.e_sp} = __stack_top`);
  assert.ok(h.e_ss * 16 + h.e_sp <= image + h.e_minalloc * 16, "SS:SP inside load image + minalloc");
  assert.ok(h.e_minalloc * 16 >= sym.__stack_top - sym.__data_size,
    `minalloc ${h.e_minalloc * 16} bytes covers bss + stack (${sym.__stack_top - sym.__data_size})`);
});

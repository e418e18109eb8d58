// probe.js -- the machine state a DOS program must give back, seen before and
// after RAYCASTR: VEC.COM (tests/emu/vectors.asm, assembled with nasm) prints
// the int 8, 9, 1Bh and 23h vectors, the CPU fault and int 24h vectors (FVEC) and
// a STATE line (BIOS shift flags 40:17h-18h and 40:96h, bytes waiting in the
// BIOS key buffer, video mode, DOS memory held by other programs: a block
// left behind shows there).  withProbe(opts) runs it around the program;
// probed(r) gives the lines; checkProbe compares them.
"use strict";
const { harness } = require("./common");
const { dosCom } = require("./nasm");

let com = null;
function vecCom(exe) {
  if (!com) com = dosCom("vectors", exe);
  return com;
}

function withProbe(opts) {
  return { ...opts, files: [...(opts.files ?? []), { path: "VEC.COM", contents: vecCom(opts.exe) }],
    before: [...(opts.before ?? []), "VEC.COM"], then: ["VEC.COM", ...(opts.then ?? [])] };
}

function probed(r) {
  const lines = harness.cleanText(r.raw).split("\n");
  return {
    vec: lines.filter((l) => /^VEC( [0-9A-F]{4}:[0-9A-F]{4}){4}$/.test(l)),
    fvec: lines.filter((l) => /^FVEC( [0-9A-F]{4}:[0-9A-F]{4}){9}$/.test(l)),
    state: lines.filter((l) => /^STATE( [0-9A-F]{4}){5}$/.test(l)),
  };
}

// Vectors, shift flags, key buffer, video mode and the DOS memory chain as found.
function checkProbe(check, label, r, { state = true } = {}) {
  const p = probed(r);
  check(p.vec.length === 2 && p.vec[0] === p.vec[1], `${label}: int 8/9/1Bh/23h as found: ${JSON.stringify(p.vec)}`);
  check(p.fvec.length === 2 && p.fvec[0] === p.fvec[1],
    `${label}: int 0/1/3/5/6/7/0Ch/0Dh/24h as found: ${JSON.stringify(p.fvec)}`);
  if (state)
    check(p.state.length === 2 && p.state[0] === p.state[1],
      `${label}: BIOS keyboard flags and buffer, video mode, DOS memory chain as found: ${JSON.stringify(p.state)}`);
  return p;
}

module.exports = { vecCom, withProbe, probed, checkProbe };

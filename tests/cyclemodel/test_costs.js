// test_costs.js -- the cost table on hand-written trace lines: each expected
// figure is worked out by hand from the manuals' counts and the machine
// assumptions in tools/cyclemodel/costs.js (386SX-20: 16-bit bus, 3-clock bus
// cycles with its wait state; 500 ns per ISA VGA transfer = 10 clocks).
"use strict";
const test = require("node:test");
const assert = require("node:assert/strict");
const path = require("path");
const { fmt } = require("./lines");
const { parseLine } = require(path.join(__dirname, "../../tools/cyclemodel/trace_line"));
const { cost, formOf, mul386, components, dosboxCycles, MACHINES } = require(path.join(__dirname, "../../tools/cyclemodel/costs"));

const SX = MACHINES["386SX-20"], DX = MACHINES["386DX-33"], I486 = MACHINES["486DX2-66"];
const ins = (o) => parseLine(fmt(o));
const after = (a, o = {}) => ins({ ip: a.ip + a.len, dis: "nop", bytes: "90", ...o });
const full = (m) => ({ credit: (m.queue / m.busBytes) * (2 + m.ws) });   // queue already full

test("a register move: 2 clocks, but the SX's bus needs 3 to fetch its 2 bytes", () => {
  const a = ins({ ip: 0x100, dis: "mov  ax,bx", bytes: "89 D8" });
  assert.equal(cost(a, after(a), SX, { credit: 0 }).clocks, 3);
  assert.equal(cost(a, after(a), SX, full(SX)).clocks, 2);
  assert.equal(cost(a, after(a), I486, { credit: 0 }).clocks, 1);
});

test("a dword load is two bus cycles on the SX, one on the DX", () => {
  const a = ins({ ip: 0x100, dis: "mov  eax,[8EB0]", res: "ds:[8EB0]=0000000C", bytes: "66 A1 B0 8E" });
  // 4 (PRM) + two 3-clock bus cycles instead of one 2-clock one
  assert.equal(cost(a, after(a), SX, full(SX)).clocks, 8);
  // prefetch empty: 4 code bytes (6 clocks) + 2 data cycles (6) on the bus
  assert.equal(cost(a, after(a), SX, { credit: 0 }).clocks, 12);
  // DX: one cycle with 0.5 wait states on average
  assert.equal(cost(a, after(a), DX, full(DX)).clocks, 4.5);
  // 486: 1 + 1 for the 66h prefix + 10 % of a 12-clock miss
  assert.equal(cost(a, after(a), I486, { credit: 0 }).clocks, 1 + 1 + 1.2);
});

test("a byte store to video memory waits for the ISA card", () => {
  const a = ins({ ip: 0x100, dis: "mov  es:[di],al", res: "es:[0010]=0000", bytes: "26 88 05", es: 0xa000 });
  const c = cost(a, after(a, { es: 0xa000 }), SX, full(SX));
  assert.equal(c.base, 2);
  assert.equal(c.video, 8);           // 10 clocks of ISA transfer instead of the 2 in the PRM figure
  assert.equal(c.clocks, 10);
  const sys = ins({ ip: 0x100, dis: "mov  es:[di],al", res: "es:[0010]=0000", bytes: "26 88 05" });
  assert.equal(cost(sys, after(sys), SX, full(SX)).clocks, 3);   // 2 + the wait state
});

test("rep movsd into video memory: the count from ECX, every dword split on the bus", () => {
  const a = ins({ ip: 0x100, dis: "rep  movsd", bytes: "F3 66 A5", ecx: 7200, es: 0xa000 });
  const c = cost(a, after(a, { ecx: 0, es: 0xa000 }), SX, full(SX));
  assert.equal(c.n, 7200);
  // 7 + 4n (PRM) + n * (4: the dword read as two 3-clock cycles) + n * (18: two 10-clock ISA transfers)
  assert.equal(c.clocks, 7 + 4 * 7200 + 4 * 7200 + 18 * 7200);
  assert.equal(dosboxCycles(c), 7200);
  // DOSBox split it: the next line is the same rep with 200 left, so 7000 ran here
  const again = ins({ ip: 0x100, dis: "rep  movsd", bytes: "F3 66 A5", ecx: 200, es: 0xa000 });
  assert.equal(cost(a, again, SX, full(SX)).n, 7000);
});

test("jumps: taken costs 7+m (m: components of the next instruction), not taken 3", () => {
  const j = ins({ ip: 0x200, dis: "jne  0000B36F ($-1b)", res: "(no jmp)", bytes: "75 E5" });
  const target = ins({ ip: 0x1e7, dis: "mov  ecx,[8EB0]", res: "ds:[8EB0]=0000000C", bytes: "66 8B 0E B0 8E" });
  assert.equal(components(target), 5);   // 66, 8B, ModR/M, displacement (counted as at most 3 after the opcode)
  assert.equal(cost(j, target, SX, full(SX)).base, 12);
  assert.equal(cost(j, after(j), SX, full(SX)).base, 3);
  assert.equal(cost(j, target, I486, { credit: 0 }).base, 3);
  const state = full(SX);
  cost(j, target, SX, state);
  assert.equal(state.credit, 0, "a taken jump empties the prefetch queue");
  const l = ins({ ip: 0x200, dis: "loope 0000C40A ($-15)", bytes: "E1 EB" });
  assert.equal(cost(l, target, SX, full(SX)).base, 11 + 5);
  assert.equal(cost(l, target, I486, full(I486)).base, 7);
});

test("multiply ends early by the multiplier's top bit; divide does not", () => {
  assert.equal(mul386(0, 16), 9);
  assert.equal(mul386(0xff, 16), 14);
  assert.equal(mul386(0xffff, 16), 22);
  assert.equal(mul386(undefined, 32), 38);
  const m = ins({ ip: 0x100, dis: "mul  bx", bytes: "F7 E3", ebx: 0x000f });
  assert.equal(cost(m, after(m), SX, full(SX)).base, 10);   // ceil(log2 16) = 4 -> 4 + 6
  const im = ins({ ip: 0x100, dis: "imul dword fs:[bp+2D00]", res: "fs:[41A8]=00000003", bytes: "64 66 F7 AE 00 2D", fs: 0x1f35 });
  assert.equal(cost(im, after(im), SX, full(SX)).base, 3 + 6 + 3);   // small multiplier, from memory
  const d = ins({ ip: 0x100, dis: "div  ebx", bytes: "66 F7 F3" });
  assert.equal(cost(d, after(d), SX, full(SX)).base, 38);
  assert.equal(cost(d, after(d), I486, full(I486)).base, 40);
});

test("forms: widths, memory operands and stack traffic", () => {
  const z = formOf(ins({ dis: "movzx ebx,[esp+0014]", res: "ss:[AEE0]=00002678", bytes: "66 67 0F B7 5C 24 14" }));
  assert.deepEqual([z.cls, z.sub, z.mem.length, z.mem[0].width, z.mem[0].seg], ["movx", "rm", 1, 16, "ss"]);
  const p = formOf(ins({ dis: "push dword [ebx+00006C34]", res: "ds:[8198]=00000000", bytes: "67 66 FF B3 34 6C 00 00" }));
  assert.deepEqual(p.mem.map((a) => [a.seg, a.width, a.read, a.write]), [["ds", 32, true, false], ["ss", 32, false, true]]);
  const c = formOf(ins({ dis: "call A2F1 ($+3322)", bytes: "66 E8 22 33 00 00" }));
  assert.deepEqual([c.cls, c.sub, c.mem[0].width], ["call", "near", 32]);
  const lea = formOf(ins({ dis: "lea  ecx,[eax+0001]", res: "ds:[0001]=4E4C4C55", bytes: "66 67 8D 48 01" }));
  assert.equal(lea.mem.length, 0, "lea reads no memory");
  // base + index in the effective address: +1 clock on the 386 (PRM 17.2.2.3)
  const bi = ins({ ip: 0x100, dis: "mov  al,[bx+si]", res: "ds:[1234]=0000", bytes: "8A 00" });
  assert.equal(cost(bi, after(bi), SX, full(SX)).base, 5);
});

test("a form the table does not know is flagged, not silently priced", () => {
  const f = ins({ ip: 0x100, dis: "fsin", bytes: "D9 FE" });
  const c = cost(f, after(f), SX, full(SX));
  assert.equal(c.known, false);
});

test("a disassembly cut at 30 characters still has its immediate operand", () => {
  const a = ins({ ip: 0x100, dis: "mov  byte [esi+ebp*4+00000787],05", bytes: "67 C6 84 AE 87 07 00 00 05" });
  assert.equal(a.dis.length, 30);
  const c = cost(a, after(a), SX, full(SX));
  assert.equal(c.known, true);
  assert.equal(c.base, 2 + 1);   // mov m,i with base and index
});

test("an x87 load of a double: the 387's 25 clocks and four SX bus cycles", () => {
  const a = ins({ ip: 0x100, dis: "fldq [9F34]", res: "ds:[9F34]=00000000", bytes: "DD 06 34 9F" });
  const c = cost(a, after(a), SX, full(SX));
  assert.equal(c.known, true);
  assert.equal(c.base, 25);
  assert.equal(c.clocks, 25 + 4 * 3 - 2); // 8 bytes: four 3-clock cycles instead of one 2-clock one
  const r = ins({ ip: 0x100, dis: "fmul st(3)", bytes: "D8 CB" });
  assert.equal(cost(r, after(r), SX, full(SX)).base, 43);
});

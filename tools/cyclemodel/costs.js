// costs.js -- what one traced instruction costs on a real 386SX, 386DX or
// 486, in CPU clocks.  DOSBox charges about one cycle per instruction; real
// chips charge per instruction *form* (mnemonic, register/memory/immediate,
// width), then the bus: a dword on the SX's 16-bit bus is two bus cycles,
// every bus cycle pays the wait states, a taken jump refills the prefetch
// queue, and a write to video memory (A000h) waits for the ISA VGA card.
//
// Sources (every base figure below cites one of them in its `src`):
//   PRM386  Intel 80386 Programmer's Reference Manual (1986, 230985), ch. 17,
//           the "Clocks" column per instruction (real mode), and 17.2.2.3
//           (clock-count assumptions: prefetched, 0 wait states, +1 for an
//           effective address with base and index, +m after a transfer);
//           transcribed per mnemonic in HelpPC 2.10 (D. Jurgens 1991),
//           https://docs.huihoo.com/help-pc/asm-<mnemonic>.html (386 column).
//   SX      Intel386 SX Microprocessor data sheet (240187-008, 1994): 16-bit
//           data bus, two-clock bus cycles; a 32-bit operand takes two.
//   PRM486  Intel i486 Microprocessor Programmer's Reference Manual (1990),
//           instruction clock counts (cache hit); HelpPC's 486 column.
//   387     Intel 387 DX Math CoProcessor data sheet (240448), the
//           instruction set table's clock counts (a range: its midpoint),
//           and the i486 PRM's floating-point clock counts (x87 below), as
//           86Box tabulates both (86Box's src/cpu/x87_timings.c, x87_timings_387
//           and x87_timings_486); checked entry by entry against it
//           (it prices fsub and the popping forms as fadd: the 387 figures
//           for those are the data sheet's own).
// Everything else (wait states, ISA VGA write time, 486 cache misses,
// DOSBox callbacks) is an assumption of MACHINES and is stated in the docs.
"use strict";

// Base clocks per class and operand kinds ("rr" register,register; "rm"
// register,memory; "mr" memory,register; "ri"/"mi" immediate; "r"/"m" one
// operand).  [386, 486]; a function of the width for multiply and divide.
const T = {
  mov:   { rr: [2, 1], rm: [4, 1], mr: [2, 1], ri: [2, 1], mi: [2, 1], src: "PRM386/PRM486 MOV" },
  movs_r:{ rr: [2, 3], rm: [5, 9], mr: [2, 3], src: "PRM386/PRM486 MOV Sreg (real mode)" },
  alu:   { rr: [2, 1], ri: [2, 1], rm: [6, 2], mr: [7, 3], mi: [7, 3], src: "PRM386/PRM486 ADD ADC SUB SBB AND OR XOR" },
  cmp:   { rr: [2, 1], ri: [2, 1], rm: [6, 2], mr: [5, 2], mi: [5, 2], src: "PRM386/PRM486 CMP" },
  test:  { rr: [2, 1], ri: [2, 1], rm: [5, 2], mr: [5, 2], mi: [5, 2], src: "PRM386/PRM486 TEST" },
  incdec:{ r: [2, 1], m: [6, 3], src: "PRM386/PRM486 INC DEC NEG NOT" },
  shift: { r: [3, 2], m: [7, 4], src: "PRM386/PRM486 SHL SHR SAR ROL ROR (imm/CL; 486 by 1: 3)" },
  rcx:   { r: [9, 3], m: [10, 4], src: "PRM386/PRM486 RCL RCR" },
  dshift:{ r: [3, 2], m: [7, 3], src: "PRM386/PRM486 SHLD SHRD" },
  movx:  { rr: [3, 3], rm: [6, 3], src: "PRM386/PRM486 MOVZX MOVSX" },
  lea:   { rm: [2, 1], src: "PRM386/PRM486 LEA" },
  xchg:  { rr: [3, 3], rm: [5, 5], mr: [5, 5], src: "PRM386/PRM486 XCHG" },
  push:  { r: [2, 1], m: [5, 4], i: [2, 1], s: [2, 3], src: "PRM386/PRM486 PUSH" },
  pop:   { r: [4, 1], m: [5, 6], s: [7, 3], src: "PRM386/PRM486 POP (Sreg real mode)" },
  pushf: { "": [4, 4], src: "PRM386/PRM486 PUSHF" },
  popf:  { "": [5, 9], src: "PRM386/PRM486 POPF" },
  pusha: { "": [18, 11], src: "PRM386/PRM486 PUSHA" },
  popa:  { "": [24, 9], src: "PRM386/PRM486 POPA" },
  conv:  { "": [3, 3], src: "PRM386/PRM486 CBW CWDE (CWD CDQ: 2 on the 386)" },
  cwd:   { "": [2, 3], src: "PRM386/PRM486 CWD CDQ" },
  flag:  { "": [2, 2], src: "PRM386/PRM486 CLC STC CMC CLD STD" },
  intf:  { "": [3, 5], src: "PRM386/PRM486 CLI STI" },
  nop:   { "": [3, 1], src: "PRM386/PRM486 NOP" },
  lahf:  { "": [2, 3], src: "PRM386/PRM486 LAHF SAHF" },
  setcc: { r: [4, 4], m: [5, 3], src: "PRM386/PRM486 SETcc" },
  bt:    { rr: [3, 3], ri: [3, 3], mr: [12, 8], mi: [6, 3], src: "PRM386/PRM486 BT" },
  lxs:   { rm: [7, 6], src: "PRM386/PRM486 LDS LES LFS LGS LSS (real mode)" },
  leave: { "": [4, 5], src: "PRM386/PRM486 LEAVE" },
  xlat:  { "": [5, 4], src: "PRM386/PRM486 XLAT" },
  inp:   { "": [12, 14], src: "PRM386/PRM486 IN (real mode)" },
  outp:  { "": [10, 16], src: "PRM386/PRM486 OUT (real mode)" },
  // transfers: 386 figures get +m (components of the next instruction), 486 figures are final
  jcc:   { taken: [7, 3], not: [3, 1], src: "PRM386/PRM486 Jcc (386: 7+m taken)" },
  jmp:   { near: [7, 3], ind: [7, 5], far: [12, 17], src: "PRM386/PRM486 JMP (386: +m)" },
  call:  { near: [7, 3], ind: [7, 5], far: [17, 18], src: "PRM386/PRM486 CALL (386: +m)" },
  ret:   { near: [10, 5], far: [18, 13], src: "PRM386/PRM486 RET (386: +m)" },
  loop:  { taken: [11, 7], not: [11, 6], src: "PRM386/PRM486 LOOP LOOPE LOOPNE (386: 11+m)" },
  jcxz:  { taken: [9, 8], not: [5, 5], src: "PRM386/PRM486 JCXZ JECXZ (386: 9+m)" },
  int:   { "": [37, 26], src: "PRM386/PRM486 INT n (real mode, 386: +m)" },
  iret:  { "": [22, 15], src: "PRM386/PRM486 IRET (real mode, 386: +m)" },
  // string instructions: [fixed, per iteration] without rep; with rep
  movs:  { one: [[7, 0], [7, 0]], rep: [[7, 4], [12, 3]], src: "PRM386/PRM486 MOVS, REP MOVS (386 7+4n, 486 12+3n)" },
  stos:  { one: [[4, 0], [5, 0]], rep: [[5, 5], [7, 4]], src: "PRM386/PRM486 STOS, REP STOS (386 5+5n, 486 7+4n)" },
  lods:  { one: [[5, 0], [5, 0]], rep: [[5, 6], [7, 4]], src: "PRM386/PRM486 LODS, REP LODS" },
  cmps:  { one: [[10, 0], [8, 0]], rep: [[5, 9], [7, 7]], src: "PRM386/PRM486 CMPS, REPE CMPS" },
  scas:  { one: [[7, 0], [6, 0]], rep: [[5, 8], [7, 5]], src: "PRM386/PRM486 SCAS, REPE SCAS" },
};
// The x87 forms (the 387 beside a 386, the 486's own unit), [387, 486] by
// operand: st (register), m32r m64r m80r (real), m16i m32i m64i (integer).
// The 386 waits for each: the 387's time is charged in full, and its memory
// operand's bus cycles on top (an SX moves a double in four).
const X87 = {
  fld:    { st: [14, 4], m32r: [20, 3], m64r: [25, 3], m80r: [44, 6] },
  fild:   { m16i: [63, 14], m32i: [49, 11], m64i: [62, 11] },
  fst:    { st: [11, 3], m32r: [44, 7], m64r: [45, 8] },
  fstp:   { st: [12, 3], m32r: [44, 7], m64r: [45, 8], m80r: [53, 6] },
  fist:   { m16i: [89, 32], m32i: [86, 32] },
  fistp:  { m16i: [89, 32], m32i: [86, 32], m64i: [89, 32] },
  fadd:   { st: [29, 14], m32r: [28, 14], m64r: [33, 14], m16i: [78, 27], m32i: [64, 25] },
  faddp:  { st: [27, 14] },
  fsub:   { st: [32, 14], m32r: [28, 14], m64r: [32, 14], m16i: [74, 27], m32i: [64, 25] },
  fsubp:  { st: [30, 14] },
  fmul:   { st: [43, 16], m32r: [31, 11], m64r: [45, 14], m16i: [82, 23], m32i: [72, 22] },
  fmulp:  { st: [43, 16] },
  fdiv:   { st: [88, 73], m32r: [89, 73], m64r: [94, 73], m16i: [137, 85], m32i: [125, 84] },
  fdivp:  { st: [91, 73] },
  fcom:   { st: [24, 4], m32r: [26, 4], m64r: [31, 4], m16i: [73, 18], m32i: [60, 16] },
  fcompp: { st: [26, 5] },
  fucom:  { st: [24, 4] },
  fucompp:{ st: [26, 5] },
  ftst:   { st: [28, 4] },
  fxch:   { st: [18, 4] },
  fld1:   { st: [24, 4] },
  fldz:   { st: [20, 4] },
  fnstsw: { st: [13, 3], m16i: [15, 3] },
  fnstcw: { m16i: [15, 3] },
  fldcw:  { m16i: [19, 4] },
  fninit: { st: [33, 17] },
};
const X87_SRC = "387 (Intel 387 DX data sheet 240448, range midpoints; i486 PRM; as 86Box's x87_timings.c)";
// Which x87 operation and operand an instruction is, from its bytes (ESC
// D8..DF and the ModR/M byte: DOSBox's disassembly of them varies), with
// the memory width; null if not one the table names.  A "p" or "r" variant
// (fcomp, fsubr, fdivrp ...) costs what its plain form does.
const ARITH = ["fadd", "fmul", "fcom", "fcom", "fsub", "fsub", "fdiv", "fdiv"];
function x87Of(ins) {
  const b = ins.bytes, at = ins.pre.count, esc = b[at], modrm = b[at + 1];
  if (esc < 0xd8 || esc > 0xdf || modrm === undefined) return null;
  const reg = (modrm >> 3) & 7, n = esc - 0xd8;
  if (modrm < 0xc0) { // memory
    const mem = [
      [ARITH[reg], "m32r", 32],
      [["fld", null, "fst", "fstp", null, "fldcw", null, "fnstcw"][reg], ["m32r", null, "m32r", "m32r", null, "m16i", null, "m16i"][reg], reg >= 5 ? 16 : 32],
      [ARITH[reg], "m32i", 32],
      [["fild", null, "fist", "fistp", null, "fld", null, "fstp"][reg], reg >= 5 ? "m80r" : "m32i", reg >= 5 ? 80 : 32],
      [ARITH[reg], "m64r", 64],
      [["fld", null, "fst", "fstp", null, null, null, "fnstsw"][reg], reg === 7 ? "m16i" : "m64r", reg === 7 ? 16 : 64],
      [ARITH[reg], "m16i", 16],
      [["fild", null, "fist", "fistp", null, "fild", null, "fistp"][reg], reg >= 5 ? "m64i" : "m16i", reg >= 5 ? 64 : 16],
    ][n];
    return mem[0] ? { op: mem[0], operand: mem[1], width: mem[2], write: /^fst|^fist|^fnst/.test(mem[0]) } : null;
  }
  const r = modrm & 7;
  if (n === 0 || n === 4) return { op: ARITH[reg], operand: "st" };
  if (n === 6) return { op: modrm === 0xd9 ? "fcompp" : ARITH[reg] + (reg === 2 || reg === 3 ? "" : "p"), operand: "st" };
  if (n === 1) {
    if (reg === 0) return { op: "fld", operand: "st" };
    if (reg === 1) return { op: "fxch", operand: "st" };
    return { op: { 0xe4: "ftst", 0xe8: "fld1", 0xee: "fldz" }[modrm] || null, operand: "st" };
  }
  if (n === 5) return { op: [null, null, "fst", "fstp", "fucom", "fucom"][reg] || null, operand: "st" };
  if (n === 2 && modrm === 0xe9) return { op: "fucompp", operand: "st" };
  if (n === 3 && modrm === 0xe3) return { op: "fninit", operand: "st" };
  if (n === 7 && modrm === 0xe0) return { op: "fnstsw", operand: "st" };
  return { op: null, operand: "st" };
}

// Multiply: the 386 ends early by the multiplier's top bit (PRM386 MUL/IMUL
// note: 9 if it is 0, else max(ceil(log2 |m|), 3) + 6, capped at 14/22/38 for
// 8/16/32 bits; +3 from memory); the 486 is 13..18/26/42, taken at its top.
const MUL_MAX = { 8: 14, 16: 22, 32: 38 }, MUL486 = { 8: 18, 16: 26, 32: 42 };
const DIV = { div: { 8: [14, 16], 16: [22, 24], 32: [38, 40] }, idiv: { 8: [19, 19], 16: [27, 27], 32: [43, 43] } };
const MULDIV_SRC = "PRM386/PRM486 MUL IMUL (early-out formula) DIV IDIV (+3 from memory on the 386, +1 on the 486)";

const ALU = new Set(["add", "adc", "sub", "sbb", "and", "or", "xor"]);
const SHIFT = new Set(["shl", "sal", "shr", "sar", "rol", "ror"]);
const JCC = /^j(n?[abceglopsz]|n?[abgl]e|p[eo]|nae|nbe|nge|nle)$/;
const REG = { 8: /^(al|ah|bl|bh|cl|ch|dl|dh)$/, 16: /^(ax|bx|cx|dx|si|di|bp|sp)$/, 32: /^e(ax|bx|cx|dx|si|di|bp|sp)$/ };
const SREG = /^(es|cs|ss|ds|fs|gs)$/;

function kindOf(op) {
  if (op.includes("[")) return "m";
  if (SREG.test(op)) return "s";
  if (REG[8].test(op) || REG[16].test(op) || REG[32].test(op)) return "r";
  return "i";
}
function regWidth(op) { return REG[32].test(op) ? 32 : REG[16].test(op) ? 16 : REG[8].test(op) ? 8 : 0; }

// The form of one instruction: {cls, mnem, kinds, width, mem: [{seg, width, write, read}], rep}.
// Memory widths and segments come from the operands and DOSBox's analysis
// column ("fs:[41A8]=..."); the stack traffic of push/pop/call/ret is added too.
function formOf(ins) {
  let words = ins.dis.split(/\s+/);
  while (/^(rep|repe|repz|repne|repnz|lock)$/.test(words[0])) words = words.slice(1);
  const mnem = words[0] || "?";
  const ops = words.slice(1).join(" ").replace(/\b(byte|word|dword)\s+/g, (m) => m.trim() + ":").split(",").map((s) => s.trim()).filter(Boolean);
  const sizeKw = (ins.dis.match(/\b(byte|dword|word)\b/) || [])[1];
  const explicit = sizeKw === "byte" ? 8 : sizeKw === "dword" ? 32 : sizeKw === "word" ? 16 : 0;
  const clean = ops.map((o) => o.replace(/^(byte|word|dword):/, ""));
  const kinds = clean.map(kindOf);
  // DOSBox cuts the disassembly at 30 characters, which can drop an
  // immediate operand ("mov byte [esi+ebp*4+00000787],..."): the opcode says.
  if (ins.dis.length >= 30 && kinds.length === 1 && [0xc6, 0xc7, 0x80, 0x81, 0x83].includes(ins.opcode[0])) kinds.push("i");
  const deflt = ins.pre.op32 ? 32 : 16;
  let width = explicit || clean.map(regWidth).find((w) => w) || deflt;
  const stack = (w, write, n = 1) => Array.from({ length: n }, () => ({ seg: "ss", width: w, read: !write, write }));
  const memSeg = (ins.res.match(/^(es|cs|ss|ds|fs|gs):\[/) || [])[1] || ins.pre.seg || "ds";
  const memOp = kinds.indexOf("m");
  let cls = "unknown", sub = kinds.join("").replace(/s/g, "r");
  let mem = [];
  const operandMem = (read, write, w = width) => { if (memOp >= 0) mem.push({ seg: memSeg, width: w, read, write }); };
  const sm = mnem.match(/^(movs|stos|lods|cmps|scas)([bwd])$/);
  if (sm) {
    cls = sm[1];
    width = { b: 8, w: 16, d: 32 }[sm[2]];
    sub = ins.pre.rep ? "rep" : "one";
    const src = { seg: ins.pre.seg || "ds", width, read: true, write: false };
    const dst = (write) => ({ seg: "es", width, read: !write, write });
    mem = { movs: [src, dst(true)], stos: [dst(true)], lods: [src], cmps: [src, dst(false)], scas: [dst(false)] }[cls];
  } else if (mnem === "mov") {
    cls = kinds.includes("s") ? "movs_r" : "mov";
    operandMem(memOp === 1, memOp === 0);
  } else if (ALU.has(mnem)) { cls = "alu"; operandMem(true, memOp === 0); }
  else if (mnem === "cmp" || mnem === "test") { cls = mnem; operandMem(true, false); }
  else if (/^(inc|dec|neg|not)$/.test(mnem)) { cls = "incdec"; operandMem(true, true); }
  else if (SHIFT.has(mnem) || /^rc[lr]$/.test(mnem)) { cls = SHIFT.has(mnem) ? "shift" : "rcx"; sub = kinds[0]; operandMem(true, true); }
  else if (mnem === "shld" || mnem === "shrd") { cls = "dshift"; sub = kinds[0]; operandMem(true, true); }
  else if (mnem === "movzx" || mnem === "movsx") {
    cls = "movx"; sub = kinds[1] === "m" ? "rm" : "rr";
    operandMem(true, false, ins.opcode[1] === 0xb6 || ins.opcode[1] === 0xbe ? 8 : 16);
  } else if (mnem === "lea") { cls = "lea"; sub = "rm"; }
  else if (mnem === "xchg") { cls = "xchg"; operandMem(true, true); }
  else if (mnem === "push") {
    cls = "push"; sub = kinds[0];
    if (sub === "i" && !ins.pre.op32) width = 16;
    operandMem(true, false); mem.push(...stack(sub === "s" ? 16 : width, true));
  } else if (mnem === "pop") { cls = "pop"; sub = kinds[0]; mem.push(...stack(sub === "s" ? 16 : width, false)); operandMem(false, true); }
  else if (/^(pushf|pushfd|popf|popfd|pusha|pushad|popa|popad)$/.test(mnem)) {
    cls = mnem.replace(/d$/, ""); sub = "";
    const n = cls.endsWith("a") ? 8 : 1;
    mem.push(...stack(deflt, cls.startsWith("push"), n));
  } else if (/^(cbw|cwde)$/.test(mnem)) { cls = "conv"; sub = ""; }
  else if (/^(cwd|cdq)$/.test(mnem)) { cls = "cwd"; sub = ""; }
  else if (/^(clc|stc|cmc|cld|std)$/.test(mnem)) { cls = "flag"; sub = ""; }
  else if (mnem === "cli" || mnem === "sti") { cls = "intf"; sub = ""; }
  else if (mnem === "nop") { cls = "nop"; sub = ""; }
  else if (mnem === "lahf" || mnem === "sahf") { cls = "lahf"; sub = ""; }
  else if (/^set/.test(mnem)) { cls = "setcc"; sub = kinds[0]; width = 8; operandMem(false, true); }
  else if (/^bt[crs]?$/.test(mnem)) { cls = "bt"; operandMem(true, mnem !== "bt"); }
  else if (/^l[defgs]s$/.test(mnem)) { cls = "lxs"; sub = "rm"; operandMem(true, false, width + 16); }
  else if (mnem === "leave") { cls = "leave"; sub = ""; mem.push(...stack(deflt, false)); }
  else if (mnem === "xlat") { cls = "xlat"; sub = ""; mem.push({ seg: ins.pre.seg || "ds", width: 8, read: true, write: false }); }
  else if (mnem === "in") { cls = "inp"; sub = ""; }
  else if (mnem === "out") { cls = "outp"; sub = ""; }
  else if (JCC.test(mnem)) { cls = "jcc"; sub = "cond"; }
  else if (/^loop/.test(mnem)) { cls = "loop"; sub = "cond"; }
  else if (/^jcxz|^jecxz/.test(mnem)) { cls = "jcxz"; sub = "cond"; }
  else if (mnem === "jmp" || mnem === "call") {
    cls = mnem;
    sub = ins.opcode[0] === 0xea || ins.opcode[0] === 0x9a ? "far" : kinds[0] === "i" ? "near" : "ind";
    if (ins.opcode[0] === 0xff && ins.bytes.length > ins.pre.count + 1 && ((ins.bytes[ins.pre.count + 1] >> 3) & 7) % 2 === 1) sub = "far";
    operandMem(true, false);
    if (mnem === "call") mem.push(...stack(deflt, true, sub === "far" ? 2 : 1));
  } else if (/^ret/.test(mnem)) {
    cls = "ret"; sub = mnem === "retf" || ins.opcode[0] === 0xcb || ins.opcode[0] === 0xca ? "far" : "near";
    mem.push(...stack(deflt, false, sub === "far" ? 2 : 1));
  } else if (mnem === "int") { cls = "int"; sub = ""; mem.push(...stack(16, true, 3), { seg: "ivt", width: 32, read: true, write: false }); }
  else if (mnem === "iret") { cls = "iret"; sub = ""; mem.push(...stack(16, false, 3)); }
  else if (/^(mul|imul|div|idiv)$/.test(mnem)) {
    cls = mnem; sub = kinds.length > 1 && mnem === "imul" ? kinds.slice(0, 2).join("") : kinds[0];
    operandMem(true, false);
  } else if (mnem === "callback") { cls = "callback"; sub = ""; }
  else if (/^f/.test(mnem)) {
    const x = x87Of(ins);
    cls = "x87"; sub = x && x.op ? `${x.op} ${x.operand}` : "unknown";
    if (x && x.width) { width = x.width; mem.push({ seg: memSeg, width: x.width, read: !x.write, write: x.write }); }
  }
  return { cls, mnem, sub, kinds, width, mem, rep: !!sm && ins.pre.rep };
}

// Components of an instruction for the 386's "+m" (PRM386 17.2.2.3: each
// prefix and opcode byte is one, the ModR/M-and-SIB bytes, the whole
// displacement and the whole immediate one each); without a decoder the
// bytes after the opcode count as at most three components.
function components(ins) {
  const rest = ins.len - ins.pre.count - ins.opcode.length;
  return ins.pre.count + ins.opcode.length + Math.min(Math.max(rest, 0), 3);
}

// The 386's multiply: clocks for multiplier value v of width w.
function mul386(v, w) {
  if (v === undefined) return MUL_MAX[w];
  const a = Math.abs(v | 0) >>> 0;
  if (a === 0) return 9;
  return Math.min(MUL_MAX[w], Math.max(Math.ceil(Math.log2(a + 1)), 3) + 6);
}

// The r/m operand's value where the trace shows it (register, or DOSBox's
// "seg:[addr]=value" for memory), for the early-out multiply.
function rmValue(ins, form) {
  const op = ins.dis.split(/\s+/).slice(1).join(" ").split(",")[form.sub.length === 2 ? 1 : 0] || "";
  const r = op.trim();
  const m = ins.res.match(/=([0-9A-F]+)$/);
  if (r.includes("[")) return m ? parseInt(m[1], 16) : undefined;
  const r32 = "e" + r.replace(/^e/, "").replace(/[lh]$/, "x");
  if (!(r32 in ins.regs)) return undefined;
  const v = ins.regs[r32];
  const w = regWidth(r);
  if (w === 8) return r.endsWith("h") ? (v >> 8) & 0xff : v & 0xff;
  return w === 16 ? ((v & 0xffff) << 16) >> 16 : v | 0;
}

// Base clocks (the manuals' figure) of a form on cpu "386" or "486";
// taken: did control go elsewhere; n: string iterations; next: the next
// instruction (for +m).  Returns {clocks, src} or clocks = null if unknown.
function baseClocks(ins, form, cpu, taken, n, next) {
  const c = cpu === "486" ? 1 : 0;
  const m = cpu === "386" && next ? components(next) : 0;
  const row = T[form.cls];
  if (form.cls in DIV) {
    return { clocks: DIV[form.cls][form.width][c] + (form.kinds[0] === "m" ? (c ? 1 : 3) : 0), src: MULDIV_SRC };
  }
  if (form.cls === "mul" || form.cls === "imul") {
    const w = form.width;
    const v = form.kinds.length === 3 ? parseInt(ins.dis.split(",")[2], 16) : rmValue(ins, form);
    const clocks = c ? MUL486[w] : mul386(v, w) + (form.kinds.includes("m") ? 3 : 0);
    return { clocks, src: MULDIV_SRC };
  }
  if (form.cls === "callback") return { clocks: 0, src: "DOSBox callback (a native BIOS/DOS service): MACHINES.service" };
  if (form.cls === "x87") {
    const [op, operand] = form.sub.split(" "), pair = X87[op] && X87[op][operand];
    return pair ? { clocks: pair[c], src: X87_SRC } : { clocks: null, src: `unknown x87 form ${form.sub}` };
  }
  if (!row) return { clocks: null, src: "unknown form" };
  if (row.one) {
    const [fixed, per] = row[form.sub][c];
    return { clocks: fixed + per * n, src: row.src };
  }
  let key = form.sub;
  if (row.taken) key = taken ? "taken" : "not";
  const pair = row[key];
  if (!pair) return { clocks: null, src: `unknown operands ${form.cls} ${key}` };
  const transfer = /^(jcc|jmp|call|ret|loop|jcxz|int|iret)$/.test(form.cls);
  let clocks = pair[c] + (transfer && taken ? m : 0);
  // PRM386 17.2.2.3: +1 when the effective address has a base and an index.
  const ea = (ins.dis.match(/\[([^\]]*)\]/) || [])[1] || "";
  if (!c && (ea.match(/\be?(ax|bx|cx|dx|si|di|bp|sp)\b/g) || []).length > 1) clocks += 1;
  // PRM486: a 66/67 prefix costs one clock (segment overrides are free).
  if (c) clocks += (ins.pre.op32 ? 1 : 0) + (ins.pre.addr32 ? 1 : 0);
  return { clocks, src: row.src };
}

// The machines.  ws: wait states per system-memory bus cycle; busBytes: data
// bus width; video: ns per ISA transfer and its width; the 486 line adds a
// cache (code always hits; data reads miss at missRate, costing missClocks).
const MACHINES = {
  "386SX-20": { cpu: "386", mhz: 20, busBytes: 2, ws: 1, queue: 16, video: { ns: 500, bytes: 2 }, service: 200,
    note: "16-bit bus, 1 wait state, 16-bit ISA VGA" },
  "386DX-33": { cpu: "386", mhz: 33, busBytes: 4, ws: 0.5, queue: 16, video: { ns: 500, bytes: 2 }, service: 200,
    note: "32-bit bus, 0-1 wait states (0.5 on average), 16-bit ISA VGA" },
  "486DX2-66": { cpu: "486", mhz: 66, busBytes: 4, ws: 0, queue: 32, video: { ns: 500, bytes: 2 }, service: 200,
    missRate: 0.1, missClocks: 12, note: "8 KB cache: code hits, 10 % of data reads miss (12 clocks), 16-bit ISA VGA" },
};

const isVideo = (seg) => seg >= 0xa000 && seg < 0xb000;

// The full cost of one instruction on a machine: {clocks, base, src, mem,
// video, fetch} where mem/video are the bus and ISA additions.  state holds
// the prefetch credit between instructions (see below).
function cost(ins, next, mach, state) {
  const form = ins.st ? (ins.st.form ??= formOf(ins)) : formOf(ins);
  const fall = ins.cs === (next && next.cs) && next.ip === ((ins.ip + ins.len) & 0xffff);
  const taken = next ? !fall : false;
  // rep: the iterations actually run here are ECX before minus ECX after
  // (DOSBox may split a long rep across its time slices, logging it twice).
  let n = 1;
  if (form.rep) {
    const mask = ins.pre.addr32 ? 0xffffffff : 0xffff;
    const before = ins.regs.ecx & mask, after = next ? next.regs.ecx & mask : 0;
    n = Math.max(0, before - after);
  }
  const base = baseClocks(ins, form, mach.cpu, taken, n, next);
  let clocks = base.clocks ?? 2;
  if (form.cls === "callback") clocks = mach.service;
  const clk = 1000 / mach.mhz; // ns per clock
  let memExtra = 0, videoExtra = 0, busData = 0;
  const reps = form.rep ? n : 1;
  for (const a of form.mem) {
    const segVal = a.seg === "ivt" ? 0 : ins.regs[a.seg];
    const bytes = Math.ceil(a.width / 8);
    if (isVideo(segVal) && (a.write || a.read)) {
      // ISA: every transfer of the card's width takes video.ns; the CPU waits
      // (no write buffer on a 386; a 486's fills at once in a blit).
      const transfers = Math.ceil(bytes / mach.video.bytes);
      const ns = transfers * mach.video.ns;
      videoExtra += reps * Math.max(0, ns / clk - (mach.cpu === "486" ? 1 : 2));
      busData += reps * ns / clk;
      continue;
    }
    const cycles = Math.ceil(bytes / mach.busBytes) * ((a.read ? 1 : 0) + (a.write ? 1 : 0));
    if (mach.cpu === "486") {
      if (a.read) memExtra += reps * (mach.missRate * mach.missClocks);
    } else {
      // PRM figures include one 2-clock bus cycle per access; add the rest.
      memExtra += reps * (cycles * (2 + mach.ws) - 2 * ((a.read ? 1 : 0) + (a.write ? 1 : 0)));
      busData += reps * cycles * (2 + mach.ws);
    }
  }
  const exec = clocks + memExtra + videoExtra;
  // Prefetch (386 only; the 486 runs from its cache): the bus must also bring
  // the instruction's bytes.  Bus time left over while the core executes
  // fills the queue (credit, at most `queue` bytes' worth); a taken transfer
  // empties it.
  let total = exec, fetch = 0;
  if (mach.cpu === "386") {
    const busCode = (ins.len / mach.busBytes) * (2 + mach.ws);
    const bus = busCode + busData;
    const cap = (mach.queue / mach.busBytes) * (2 + mach.ws);
    if (bus - state.credit > exec) { total = bus - state.credit; fetch = total - exec; state.credit = 0; }
    else state.credit = Math.min(cap, state.credit + exec - bus);
    if (taken) state.credit = 0;
  }
  return { clocks: total, base: clocks, src: base.src, mem: memExtra, video: videoExtra, fetch, form, taken, n, known: base.clocks !== null };
}

// DOSBox's own meter at fixed cycles: one cycle an instruction, and a rep
// string instruction one per iteration.
function dosboxCycles(c) { return c.form.rep ? Math.max(1, c.n) : 1; }

// "mov r,m 32" -- the key the report groups instruction forms by.
function formKey(ins, form) {
  const seg = ins.pre.seg ? ` ${ins.pre.seg}:` : "";
  const pre = (ins.pre.addr32 ? " a32" : "") + (form.rep ? " rep" : "");
  return `${form.mnem} ${form.kinds.join(",")} ${form.width}${seg}${pre}`.replace(/\s+/g, " ").trim();
}

module.exports = { T, MACHINES, formOf, baseClocks, cost, components, mul386, dosboxCycles, formKey, isVideo };

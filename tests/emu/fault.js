// fault.js -- CPU exceptions planted in copies of RAYCASTR.EXE made here: at
// the start of present_frame (once a frame, with mode 13h set and int 8 and
// 9 taken), and at the start of the program's own int 9 and int 8 handlers
// (kb_isr, timer_isr: a fault with IRQ 1 or IRQ 0 in service).  Each must
// end with "RAYCASTR: CPU fault: <what> at <cs>:<ip>" naming the CS:IP the
// CPU pushed, errorlevel 6, text mode, every vector (int 0, 1, 3, 5, 6, 7,
// 0Ch, 0Dh, 8, 9, 1Bh, 23h, 24h), the BIOS keyboard flags and buffer as
// found (probe.js), and a key typed at the next program reaching it (the
// PIC got its EOI).  Without a handler the usual one returns to the
// instruction (int 5: the BIOS Print Screen) and the run hangs.  The same
// copies run in DOSBox 0.74 too (headless: the message and errorlevel).
// Planted faults the emulators do not raise (int 7, 0Ch; 0Dh in 0.74) are not here:
// tests/unit/test_fault.cpp tries their dispatch (docs/reliability.md).
// node fault.js RAYCASTR.EXE DATA_DIR RAYCASTR.EXE.map
// ctest: timeout 600 args EXE DATA MAP
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const fs = require("fs");
const { harness, DRAWN } = require("./common");
const { withProbe, checkProbe } = require("./probe");
const { KEY_COM } = require("./refusal");
const { attack } = require("./observed");

const [EXE, DATA, MAP] = process.argv.slice(2);

// A symbol's link address (CS-relative) from the ld map, and its file
// offset: the link address + the MZ header (e_cparhdr paragraphs).
function site(exe, symbol) {
  const m = new RegExp(`^\\s+0x([0-9a-f]+)\\s+${symbol.replace(/[()*]/g, "\\$&")}$`, "m").exec(fs.readFileSync(MAP, "utf8"));
  assert.ok(m, `${symbol} in ${MAP}`);
  const at = parseInt(m[1], 16);
  return { at, offset: at + exe.readUInt16LE(8) * 16 };
}

const FRAME = "present_frame(Engine*, Beam*)";
// code: the bytes planted; ip: the offsets from the symbol the message may
// name (a fault: the instruction, a trap: the one after); keys: typed while
// it runs (a fault in int 9 needs a key).
const FAULTS = [
  { what: "divide error", at: FRAME, code: [0x31, 0xc9, 0xf7, 0xf1], ip: [2] },    // xor cx,cx / div cx
  { what: "invalid opcode", at: FRAME, code: [0x0f, 0x0b], ip: [0] },              // ud2
  // mov ax,7FFFh / bound ax,[cs:its own address]: the bounds are the BOUND's
  // own bytes, 622Eh and xx06h, both below 7FFFh; it faults at its prefix
  { what: "BOUND range exceeded", at: FRAME, code: (a) => [0xb8, 0xff, 0x7f, 0x2e, 0x62, 0x06, (a + 3) & 0xff, (a + 3) >> 8],
    ip: [3] },
  { what: "breakpoint (int 3)", at: FRAME, code: [0xcc], ip: [1] },                 // int3: IP after it
  // pushf / pop ax / or ah,1 / push ax / popf / nop: TF set, the trap comes
  // after the instruction that follows the popf
  { what: "single-step trap (int 1)", at: FRAME, code: [0x9c, 0x58, 0x80, 0xcc, 0x01, 0x50, 0x9d, 0x90], ip: [7, 8] },
  // mov ax,[0FFFFh]: a word past the segment's end, which DOSBox-X's 386
  // raises as int 0Dh and DOSBox 0.74 does not (it wraps and runs on)
  { what: "segment overrun (int 0Dh)", at: FRAME, code: [0xa1, 0xff, 0xff], ip: [0], only074: false },
  { what: "invalid opcode", label: "invalid opcode in int 9 (kb_isr)", at: "kb_isr", code: [0x0f, 0x0b], ip: [0],
    keys: [DRAWN, { tap: "SPACE" }] },
  { what: "invalid opcode", label: "invalid opcode in int 8 (timer_isr)", at: "timer_isr", code: [0x0f, 0x0b], ip: [0] },
];

function planted(exe, f) {
  const { at, offset } = site(exe, f.at);
  const patched = Buffer.from(exe);
  Buffer.from(typeof f.code === "function" ? f.code(at) : f.code).copy(patched, offset);
  const ips = f.ip.map((d) => (at + d).toString(16).toUpperCase().padStart(4, "0"));
  return { patched, re: new RegExp(`^RAYCASTR: CPU fault: ${f.what.replace(/[()]/g, "\\$&")} at [0-9A-F]{4}:(${ips.join("|")})$`) };
}

test("fault", async (t) => {
  const exe = fs.readFileSync(EXE);
  for (const f of FAULTS) {
    const label = f.label ?? `${f.what} planted in present_frame`;
    const { patched, re } = planted(exe, f);
    await t.test(label, () => attack(label, "DATA\\FIG1.SCN", async (run) => {
      const r = await run(withProbe({ exe: EXE, data: DATA, args: "DATA\\FIG1.SCN", cycles: "fixed 50000",
        timeoutMs: 90000, finalShot: true,
        files: [{ path: "RAYCASTR.EXE", contents: patched }, { path: "KEY.COM", contents: KEY_COM }], then: ["KEY.COM"],
        keys: [...(f.keys ?? []), { waitFor: "KEY?", why: "KEY.COM runs after the fault's exit" }, { tap: "K" }] }))
        .catch((e) => assert.fail(`${label}: no end (${e.message.split("\n")[0]})`));
      assert.ok(r.lines.length === 1 && re.test(r.lines[0]), `${label}: one line /${re.source}/: ${JSON.stringify(r.lines)}`);
      assert.equal(r.errorlevel, 6, `${label}: errorlevel ${r.errorlevel} = 6`);
      checkProbe((ok, msg) => assert.ok(ok, msg), label, r);
      assert.ok(harness.cleanText(r.raw).includes("GOT:k"), `${label}: a key typed afterwards reached int 16h`);
      assert.ok(r.shellContinued && r.shots.at(-1).width === 720, `${label}: the shell went on in text mode`);
    }));
    if (f.keys || f.only074 === false) continue;   // 0.74 runs headless: no key to type
    await t.test(`${label} (DOSBox 0.74)`, () => attack(`${label} (DOSBox 0.74)`, "DATA\\FIG1.SCN", async (run) => {
      const r = await run({ exe: EXE, data: DATA, args: "DATA\\FIG1.SCN", emulator: "dosbox074", cycles: "fixed 50000",
        timeoutMs: 90000, files: [{ path: "RAYCASTR.EXE", contents: patched }] })
        .catch((e) => assert.fail(`${label} (DOSBox 0.74): no end (${e.message.split("\n")[0]})`));
      assert.ok(r.lines.length === 1 && re.test(r.lines[0]), `${label} (0.74): one line /${re.source}/: ${JSON.stringify(r.lines)}`);
      assert.equal(r.errorlevel, 6, `${label} (0.74): errorlevel ${r.errorlevel} = 6`);
      assert.ok(r.shellContinued, `${label} (0.74): the shell went on`);
    }));
  }
});

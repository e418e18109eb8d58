// fault.js -- a CPU exception in the frame loop: copies of RAYCASTR.EXE made
// here whose present_frame (once a frame, with mode 13h set and int 8 and 9
// taken) starts with a divide by zero (xor cx,cx / div cx) or an invalid
// opcode (0F 0B, UD2, which DOSBox-X's 386 raises as int 6).  Each must end
// with "RAYCASTR: CPU fault: <what> at <cs>:<ip>" naming the faulting
// instruction, errorlevel 6, text mode, every vector (int 0, 6, 8, 9, 1Bh,
// 23h, 24h), the BIOS keyboard flags and buffer as found (probe.js), and a
// key typed at the next program reaching it.  Without the handler the
// usual int 0 / int 6 handler returns to the instruction and the run hangs.
// node fault.js RAYCASTR.EXE DATA_DIR RAYCASTR.EXE.map
// ctest: timeout 120 args EXE DATA MAP
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const fs = require("fs");
const { harness } = require("./common");
const { withProbe, checkProbe } = require("./probe");
const { KEY_COM } = require("./refusal");
const { attack } = require("./observed");

const [EXE, DATA, MAP] = process.argv.slice(2);
const ROUTINE = "present_frame(Engine*)";

// The routine's link address (CS-relative) from the ld map, and its file
// offset: the link address + the MZ header (e_cparhdr paragraphs).
function site(exe) {
  const m = new RegExp(`^\\s+0x([0-9a-f]+)\\s+${ROUTINE.replace(/[()*]/g, "\\$&")}$`, "m").exec(fs.readFileSync(MAP, "utf8"));
  assert.ok(m, `${ROUTINE} in ${MAP}`);
  const at = parseInt(m[1], 16);
  return { at, offset: at + exe.readUInt16LE(8) * 16 };
}

const FAULTS = [
  { what: "divide error", code: [0x31, 0xc9, 0xf7, 0xf1], ip: 2 },   // xor cx,cx / div cx: faults at the div
  { what: "invalid opcode", code: [0x0f, 0x0b], ip: 0 },            // ud2
];

test("fault", async (t) => {
  const exe = fs.readFileSync(EXE);
  const { at, offset } = site(exe);
  for (const f of FAULTS)
    await t.test(f.what, () => attack(`${f.what} planted in present_frame`, "DATA\\FIG1.SCN", async (run) => {
      const patched = Buffer.from(exe);
      Buffer.from(f.code).copy(patched, offset);
      const r = await run(withProbe({ exe: EXE, data: DATA, args: "DATA\\FIG1.SCN", cycles: "fixed 50000",
        timeoutMs: 30000, finalShot: true,
        files: [{ path: "RAYCASTR.EXE", contents: patched }, { path: "KEY.COM", contents: KEY_COM }], then: ["KEY.COM"],
        keys: [{ waitFor: "KEY?" }, { hold: "K", ms: 100 }] }))
        .catch((e) => assert.fail(`${f.what}: no end (${e.message.split("\n")[0]})`));
      const ip = (at + f.ip).toString(16).toUpperCase().padStart(4, "0");
      const re = new RegExp(`^RAYCASTR: CPU fault: ${f.what} at [0-9A-F]{4}:${ip}$`);
      assert.ok(r.lines.length === 1 && re.test(r.lines[0]), `${f.what}: one line /${re.source}/: ${JSON.stringify(r.lines)}`);
      assert.equal(r.errorlevel, 6, `${f.what}: errorlevel ${r.errorlevel} = 6`);
      checkProbe((ok, msg) => assert.ok(ok, msg), f.what, r);
      assert.ok(harness.cleanText(r.raw).includes("GOT:k"), `${f.what}: a key typed afterwards reached int 16h`);
      assert.ok(r.shellContinued && r.shots.at(-1).width === 720, `${f.what}: the shell went on in text mode`);
    }));
});

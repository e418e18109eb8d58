// critical.js -- the int 24h handler answers a critical error.  DOSBox-X's
// built-in DOS never calls int 24h (a create on an IMGMOUNT -ro image returns
// error 19 at once: emu_hostile's write-protected case), so CRIT.COM
// (tests/emu/crit.asm), resident before RAYCASTR, does what a real DOS does
// on a write-protected or absent floppy: a create on A: calls int 24h with
// the critical error code (0 write-protected, 2 not ready), keeps the
// handler's answer and fails the call with error 83 on Fail.  RAYCASTR's
// handler must answer Fail (03) once, and the message must name the reason
// it was given; the old A:\EXIST.PCX stays as it was, the machine state as
// found (probe.js).
// ctest: timeout 120
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { harness, paths, SETTLE } = require("./common");
const { withProbe, checkProbe } = require("./probe");
const { floppy } = require("./fat12");
const { attack } = require("./observed");
const { dosCom } = require("./nasm");

const CASES = [
  { code: 0, why: "disk write-protected" },
  { code: 2, why: "drive not ready" },
];

test("critical", async (t) => {
  const exist = Buffer.alloc(480, 7), crit = dosCom("crit", paths().exe);
  for (const c of CASES)
    await t.test(`critical error ${c.code}`, () => attack(`int 24h with code ${c.code} (CRIT.COM), -ro image`,
      "DATA\\FIG1.SCN /SHOT:A:\\EXIST.PCX", async (run) => {
      const r = await run(withProbe({ ...paths(), args: "DATA\\FIG1.SCN /SHOT:A:\\EXIST.PCX", cycles: "fixed 50000",
        timeoutMs: 90000, finalShot: true, keys: SETTLE,
        files: [{ path: "FLOP.IMG", contents: floppy([{ name: "EXIST.PCX", contents: exist }], 40) },
          { path: "CRIT.COM", contents: crit }],
        before: ["IMGMOUNT A FLOP.IMG -t floppy -ro", `CRIT.COM ${c.code}`],
        then: ["CRIT.COM", "COPY A:\\EXIST.PCX C:\\AFTER.PCX"], readFiles: ["AFTER.PCX"] }));
      const text = harness.cleanText(r.raw);
      assert.ok(text.includes("CRIT installed"), `code ${c.code}: CRIT.COM resident`);
      assert.ok(text.includes("CRIT calls=01 answer=03"),
        `code ${c.code}: one int 24h call, answered Fail: ${JSON.stringify(text.match(/CRIT calls=.*/g))}`);
      assert.ok(r.errorlevel === 4 && r.lines.length === 1 && r.lines[0] === `RAYCASTR: A:\\EXIST.PCX: ${c.why}`,
        `code ${c.code}: errorlevel ${r.errorlevel} = 4, '${c.why}': ${JSON.stringify(r.lines)}`);
      assert.ok(r.files["AFTER.PCX"]?.equals(exist), `code ${c.code}: EXIST.PCX unchanged (${r.files["AFTER.PCX"]?.length} bytes)`);
      checkProbe((ok, msg) => assert.ok(ok, msg), `code ${c.code}`, r);
      assert.ok(r.shellContinued && r.shots.at(-1).width === 720, `code ${c.code}: the shell went on in text mode`);
      r.lines.push(text.match(/CRIT calls=.*/)[0]);   // the attack table shows what CRIT.COM saw too
    }));
});

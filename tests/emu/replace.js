// replace.js -- the Writer's replace step on a FAT floppy image (fat12.js,
// IMGMOUNT) under an existing A:\EXIST.PCX, with the steps DOSBox-X's DOS
// always does refused: REFUSE.COM (tests/emu/refuse.asm), resident before
// RAYCASTR, fails the n-th rename (int 21h/56h), delete (41h) or close (3Eh)
// about A: with access denied.  The step is: write RCTMP00.$$$, close it,
// rename EXIST.PCX aside (RCTMP01.$$$), rename RCTMP00.$$$ to EXIST.PCX,
// delete the aside.  Each case must end with the old contents whole at
// EXIST.PCX or where the message says, or the new picture complete at
// EXIST.PCX, never neither; no RCTMPnn.$$$ but the one the message names;
// errorlevel 4, the message naming the failure, the state as found
// (probe.js).  Then the images the refusals need no resident program for:
// a read-only EXIST.PCX, a full root directory, RCTMP00-99 all present.
// ctest: timeout 300
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { harness, paths, SETTLE } = require("./common");
const { withProbe, checkProbe } = require("./probe");
const { floppy, ROOT_ENTRIES } = require("./fat12");
const { attack } = require("./observed");
const { dosCom } = require("./nasm");

const ARGS = "DATA\\FIG1.SCN /SHOT:A:\\EXIST.PCX";
const OLD = Buffer.alloc(480, 7);
const KEPT = "the new file could not be renamed into place; the old file is kept";
const ASIDE = "A:\\RCTMP01.$$$";

// What each case leaves: `old` at EXIST.PCX or at ASIDE, or the new picture.
const CASES = [
  { label: "rename of the old file aside refused", refuse: "56 1 1", why: KEPT, at: "old" },
  { label: "rename of the new file into place refused", refuse: "56 2 2", why: KEPT, at: "old" },
  { label: "rename into place and the put-back refused", refuse: "56 2 3",
    why: `the new file could not be renamed into place; its old contents are in ${ASIDE}`, at: "aside" },
  { label: "delete of the old file refused", refuse: "41 1 1",
    why: `written, but the old file could not be deleted; its old contents are in ${ASIDE}`, at: "new+aside" },
  { label: "close refused", refuse: "3E 1 1", why: "close failed; the file was not replaced", at: "old" },
  { label: "EXIST.PCX read-only", attr: 0x21, why: "file is read-only", at: "old" },
  { label: "root directory full", fill: ROOT_ENTRIES - 2, why: "directory full (no room for a new file)", at: "old" },
  { label: "RCTMP00.$$$ to RCTMP99.$$$ all present", temps: 100,
    why: "no temporary name free (RCTMP00.$$$ to RCTMP99.$$$ all exist)", at: "old" },
];

function image(c) {
  const files = [{ name: "EXIST.PCX", contents: OLD, attr: c.attr }];
  for (let i = 0; i < (c.fill ?? 0); ++i) files.push({ name: `F${i}.BIN`, contents: Buffer.from([i]) });
  for (let i = 0; i < (c.temps ?? 0); ++i)
    files.push({ name: `RCTMP${String(i).padStart(2, "0")}.$$$`, contents: Buffer.from([i]) });
  return floppy(files, 40);
}

const isPicture = (b) => b?.length > OLD.length && b[0] === 10 && b[b.length - 769] === 12;

test("replace", async (t) => {
  const refuse = dosCom("refuse", paths().exe);
  for (const c of CASES)
    await t.test(c.label, () => attack(c.label, ARGS, async (run) => {
      const r = await run(withProbe({ ...paths(), args: ARGS, cycles: "fixed 50000", timeoutMs: 90000, finalShot: true,
        keys: SETTLE,
        files: [{ path: "FLOP.IMG", contents: image(c) }, { path: "REFUSE.COM", contents: refuse }],
        before: ["IMGMOUNT A FLOP.IMG -t floppy", ...(c.refuse ? [`REFUSE.COM ${c.refuse}`] : [])],
        then: [...(c.refuse ? ["REFUSE.COM"] : []), "COPY A:\\EXIST.PCX C:\\AFTER.PCX", `COPY ${ASIDE} C:\\ASIDE.BIN`,
          ...(c.temps ? [] : ["IF EXIST A:\\RCTMP00.$$$ ECHO TEMPORARY LEFT"]),
          ...(c.at.includes("aside") || c.temps ? [] : [`IF EXIST ${ASIDE} ECHO ASIDE LEFT`])],
        readFiles: [...(c.at === "aside" ? [] : ["AFTER.PCX"]), ...(c.at.includes("aside") ? ["ASIDE.BIN"] : [])] }));
      const text = harness.cleanText(r.raw);
      if (c.refuse) {
        const seen = text.match(/REFUSE calls=.*/)?.[0];
        assert.ok(text.includes("REFUSE installed") && /refused=0[1-9]/.test(seen ?? ""),
          `${c.label}: REFUSE.COM resident and refusing: ${seen}`);
      }
      const want = `RAYCASTR: A:\\EXIST.PCX: ${c.why}`;
      assert.ok(r.errorlevel === 4 && r.lines.length === 1 && r.lines[0] === want,
        `${c.label}: errorlevel ${r.errorlevel} = 4, '${want}': ${JSON.stringify(r.lines)}`);
      const after = r.files["AFTER.PCX"], aside = r.files["ASIDE.BIN"];
      if (c.at === "old") assert.ok(after?.equals(OLD), `${c.label}: EXIST.PCX unchanged (${after?.length} bytes)`);
      if (c.at === "aside") assert.ok(aside?.equals(OLD),
        `${c.label}: the old contents whole in ${ASIDE} (${aside?.length} bytes)`);
      if (c.at === "new+aside") assert.ok(isPicture(after) && aside?.equals(OLD),
        `${c.label}: the new picture at EXIST.PCX (${after?.length} bytes), the old in ${ASIDE} (${aside?.length})`);
      assert.ok(!text.includes("TEMPORARY LEFT") && !text.includes("ASIDE LEFT"),
        `${c.label}: no temporary left but the one the message names`);
      checkProbe((ok, msg) => assert.ok(ok, msg), c.label, r);
      assert.ok(r.shellContinued && r.shots.at(-1).width === 720, `${c.label}: the shell went on in text mode`);
    }));
});

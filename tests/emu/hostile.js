// hostile.js -- issue 17's cases in DOSBox-X: DOS device names as any input
// or output, values the documentation does not allow, conflicting switches,
// control bytes in messages, a full disk under a file being replaced,
// Ctrl-C and Ctrl-Break while loading and during /SELFTEST, keys typed while
// loading and a Shift held at the start.  Every run must leave the vectors,
// the BIOS keyboard flags and buffer, the video mode and free memory as found
// (probe.js), and end in text mode with the shell going on.
// ctest: timeout 630
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { harness, paths, DRAWN } = require("./common");
const { dataFile, expectRefusal, keyAfter } = require("./refusal");
const { withProbe, checkProbe } = require("./probe");
const { floppy } = require("./fat12");
const { attack } = require("./observed");

const FIG1 = dataFile("FIG1.SCN").toString("latin1");
const scene = (name, text) => ({ path: `DATA/${name}`, contents: Buffer.from(text, "latin1") });
const withTexture2 = (file) => FIG1.replace(/^texture 2 .*$/m, `texture 2 ${file}`);
const DEVICE = /: is a device, not a file$/;

const CASES = [
  // 1. device names: never opened, so nothing waits for the console or sprays it
  { args: "DATA\\FIG1.SCN /PLAY:CON", names: "CON", why: DEVICE, level: 1 },
  { args: "DATA\\FIG1.SCN /SHOT:CON", names: "CON", why: DEVICE, level: 1 },
  { args: "DATA\\FIG1.SCN /SHOT:C:\\DATA\\PRN.PCX", names: "C:\\DATA\\PRN.PCX", why: DEVICE, level: 1 },
  { args: "DATA\\FIG1.SCN /VIEW:lpt1", names: "lpt1", why: DEVICE, level: 1 },
  { args: "DATA\\FIG1.SCN /RECORD:AUX", names: "AUX", why: DEVICE, level: 1 },
  { args: "DATA\\FIG1.SCN /LOG:NUL.TXT", names: "NUL.TXT", why: DEVICE, level: 1 },
  { args: "CLOCK$", names: "CLOCK$", why: DEVICE, level: 1 },
  { args: "DATA\\COM1.SCN", names: "DATA\\COM1.SCN", why: DEVICE, level: 1 },
  { args: "DATA\\CONTEX.SCN", files: [scene("CONTEX.SCN", withTexture2("CON"))], names: "DATA\\CON", why: DEVICE, level: 2 },
  { args: "DATA\\COMTEX.SCN", files: [scene("COMTEX.SCN", withTexture2("COM1.PCX"))], names: "DATA\\COM1.PCX", why: DEVICE, level: 2 },
  // 4. values
  { args: "/POV:96,96,5368710", names: "/POV:96,96,5368710", why: /bad value in/, level: 1 },
  { args: "/POV:96.9,96,0", names: "/POV:96.9,96,0", why: /bad value in/, level: 1 },
  { args: "/FRAMES:5.5", names: "/FRAMES:5.5", why: /bad value in/, level: 1 },
  { args: "DATA\\FLOOR.SCN", files: [scene("FLOOR.SCN", `floor 8.9\n${FIG1}`)], names: "DATA\\FLOOR.SCN:1", why: /bad number '8\.9'$/, level: 2 },
  { args: "DATA\\NULL.SCN", files: [scene("NULL.SCN", `scene a\0b\n${FIG1}`)], names: "DATA\\NULL.SCN:1", why: /NUL byte in column 8$/, level: 2 },
  { args: "DATA\\NULL2.SCN", files: [scene("NULL2.SCN", `\0gravity 9\n${FIG1}`)], names: "DATA\\NULL2.SCN:1", why: /NUL byte in column 1$/, level: 2 },
  { args: `DATA\\FIG1.SCN ${"/C ".repeat(30)}`, names: "more than 30 arguments", why: /arguments$/, level: 1 },
  { args: "DATA\\FIG1.SCN /SHOT:A.PCX /PLAY:X.RCR", names: "/SHOT and /PLAY", why: /exclude each other$/, level: 1 },
  { args: "DATA\\FIG1.SCN /SELFTEST /SHOT:A.PCX", names: "/SELFTEST and /SHOT", why: /exclude each other$/, level: 1 },
  { args: "DATA\\FIG1.SCN /VIEW:A.TXT /FRAMES:5", names: "/VIEW and /FRAMES", why: /exclude each other$/, level: 1 },
  { args: "DATA\\FIG1.SCN /SHOT:A.PCX /SHOT:B.PCX", names: "/SHOT:B.PCX", why: /bad value in/, level: 1 },
  // messages: an ESC sequence (clear screen) printed as \x1B
  { args: "DATA\\\x1b[2J.SCN", names: "DATA\\\\x1B[2J.SCN", why: /: file not found$/, level: 2 },
];

const CTRL = 341, SHIFT = 340, PAUSE = 284, C = 67;     // GLFW codes
// Held until the program's message shows the break was seen, pressed again
// after every picture: on a busy host the chord can land as int 9 is hooked.
const chord = (key, why) => [{ chord: [CTRL, key], shows: "stopped by Ctrl-Break", why }];
// The title line is printed before the scene loads, its scene name after.
const LOADING = { waitFor: "RAYCASTR 1.0: DATA\\DEMO.SCN", why: "the program started loading" };

test("hostile", async () => {
  const check = (ok, msg) => assert.ok(ok, msg);
  for (const c of CASES)
    await expectRefusal({ label: c.args.slice(0, 40), args: c.args, files: c.files ?? [], names: c.names,
      why: c.why, level: c.level });

  // A trailing Ctrl-Z (DOS editors) ends the file.
  await attack("Ctrl-Z at the end", "DATA\\CTRLZ.SCN /POV:96,96,0 /SHOT:Z.PCX", async (run) => {
    const r = await run(withProbe({ ...paths(), args: "DATA\\CTRLZ.SCN /POV:96,96,0 /SHOT:Z.PCX", cycles: "fixed 50000",
      timeoutMs: 90000, files: [scene("CTRLZ.SCN", `${FIG1}\x1a`)], readFiles: ["Z.PCX"] }));
    check(r.errorlevel === 0 && r.lines.length === 0 && r.files["Z.PCX"]?.length > 128,
      `Ctrl-Z at the end: errorlevel ${r.errorlevel}, ${JSON.stringify(r.lines)}`);
    checkProbe(check, "Ctrl-Z at the end", r);
  });

  // 2. A full disk: the old A:\EXIST.PCX stays as it was, no temporary left.
  const exist = Buffer.alloc(480, 7);
  await attack("disk full under an existing file (IMGMOUNT)", "DATA\\FIG1.SCN /SHOT:A:\\EXIST.PCX", async (run) => {
    const r = await run(withProbe({ ...paths(), args: "DATA\\FIG1.SCN /SHOT:A:\\EXIST.PCX", cycles: "fixed 50000",
      timeoutMs: 90000, files: [{ path: "FLOP.IMG", contents: floppy([{ name: "EXIST.PCX", contents: exist }], 2) }],
      before: ["IMGMOUNT A FLOP.IMG -t floppy"],
      then: ["COPY A:\\EXIST.PCX C:\\AFTER.PCX", "IF EXIST A:\\RCTMP*.* ECHO TEMPORARY LEFT"], readFiles: ["AFTER.PCX"] }));
    check(r.errorlevel === 4 && r.lines.length === 1 && /^RAYCASTR: A:\\EXIST\.PCX: disk full$/.test(r.lines[0]),
      `disk full: errorlevel ${r.errorlevel} = 4, ${JSON.stringify(r.lines)}`);
    check(r.files["AFTER.PCX"]?.equals(exist), `disk full: the old EXIST.PCX unchanged (${r.files["AFTER.PCX"]?.length} bytes)`);
    check(!harness.cleanText(r.raw).includes("TEMPORARY LEFT"), "disk full: no temporary left on A:");
    checkProbe(check, "disk full", r);
  });

  // 3. A write-protected disk (IMGMOUNT -ro): DOSBox-X's DOS returns error 19
  // (emu_critical shows the int 24h path); the file stays.
  await attack("write-protected disk (IMGMOUNT -ro)", "DATA\\FIG1.SCN /SHOT:A:\\EXIST.PCX", async (run) => {
    const r = await run(withProbe({ ...paths(), args: "DATA\\FIG1.SCN /SHOT:A:\\EXIST.PCX", cycles: "fixed 50000",
      timeoutMs: 90000, files: [{ path: "FLOP.IMG", contents: floppy([{ name: "EXIST.PCX", contents: exist }], 40) }],
      before: ["IMGMOUNT A FLOP.IMG -t floppy -ro"],
      then: ["COPY A:\\EXIST.PCX C:\\AFTER.PCX"], readFiles: ["AFTER.PCX"] }));
    check(r.errorlevel === 4 && r.lines.length === 1 && /^RAYCASTR: A:\\EXIST\.PCX: /.test(r.lines[0]),
      `write-protected: errorlevel ${r.errorlevel} = 4, ${JSON.stringify(r.lines)}`);
    check(r.files["AFTER.PCX"]?.equals(exist), `write-protected: EXIST.PCX unchanged (${r.files["AFTER.PCX"]?.length} bytes)`);
    checkProbe(check, "write-protected", r);
  });

  // A good write replaces the old file and leaves no temporary.
  await attack("/SHOT over an existing file", "DATA\\FIG1.SCN /SHOT:EXIST.PCX", async (run) => {
    const r = await run(withProbe({ ...paths(), args: "DATA\\FIG1.SCN /SHOT:EXIST.PCX", cycles: "fixed 50000",
      timeoutMs: 90000, files: [{ path: "EXIST.PCX", contents: exist }], then: ["IF EXIST RCTMP*.* ECHO TEMPORARY LEFT"],
      readFiles: ["EXIST.PCX"] }));
    check(r.errorlevel === 0 && r.files["EXIST.PCX"]?.length > 480 && r.files["EXIST.PCX"][0] === 10 &&
      !harness.cleanText(r.raw).includes("TEMPORARY LEFT"), `replace: errorlevel ${r.errorlevel}, ${r.files["EXIST.PCX"]?.length} bytes`);
  });

  // 5. Ctrl-C and Ctrl-Break while the scene loads (slowly, at 1000 cycles):
  // errorlevel 5, the one message, no report.
  for (const [label, key] of [["Ctrl-C", C], ["Ctrl-Break", PAUSE]])
    await attack(`${label} while loading (1000 cycles)`, "DATA\\DEMO.SCN /FRAMES:50", async (run) => {
      const r = await run(withProbe({ ...paths(), args: "DATA\\DEMO.SCN /FRAMES:50", cycles: "fixed 1000", timeoutMs: 90000,
        keys: [LOADING, ...chord(key, "the break was seen while loading")] }));
      check(r.errorlevel === 5 && r.lines.length === 1 && r.lines[0] === "RAYCASTR: stopped by Ctrl-Break",
        `${label} while loading: errorlevel ${r.errorlevel} = 5, ${JSON.stringify(r.lines)}`);
      checkProbe(check, `${label} while loading`, r, { state: false });
    });
  await attack("Ctrl-C during /SELFTEST", "DATA\\FIG1.SCN /SELFTEST", async (run) => {
    const r = await run(withProbe({ ...paths(), args: "DATA\\FIG1.SCN /SELFTEST", cycles: "fixed 20000", timeoutMs: 90000,
      keys: [{ waitVideo: "640x400" }, ...chord(C, "the self-test's int 9 saw Ctrl-C")] }));
    check(r.errorlevel === 5 && r.lines.length === 1 && r.lines[0] === "RAYCASTR: stopped by Ctrl-Break",
      `Ctrl-C during /SELFTEST: errorlevel ${r.errorlevel} = 5, ${JSON.stringify(r.lines)}`);
    checkProbe(check, "Ctrl-C during /SELFTEST", r, { state: false });   // Ctrl may still be held as it ends
  });

  // Keys typed while loading do not reach the next program.
  await keyAfter("D typed while loading", "DATA\\DEMO.SCN /FRAMES:30", 0, [LOADING, { tap: "D" }]);

  // A Shift held when RAYCASTR starts and released while it runs is up after it.
  await attack("Shift held at the start", "DATA\\FIG1.SCN", async (run) => {
    const r = await run(withProbe({ ...paths(), args: "DATA\\FIG1.SCN", cycles: "fixed 50000", timeoutMs: 90000,
      keys: [{ press: SHIFT }, DRAWN, { release: SHIFT }, { tap: "ESC" }] }));
    check(r.errorlevel === 0, `Shift held at the start: errorlevel ${r.errorlevel}`);
    checkProbe(check, "Shift held at the start", r);
  });
});

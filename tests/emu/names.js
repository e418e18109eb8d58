// names.js -- file names DOS would not take as typed: a wildcard (* or ?)
// in every switch that takes a file and in the scene path (DOS would create
// a file literally named *.SCN, or open whichever file matches), a name
// ending in a dot, a name with two dots, a path longer than 64 characters,
// and a wildcard in a scene's texture line (the scene reader's 8.3 check).  Each is refused before any
// file is opened or created: one line naming the file and the reason,
// errorlevel 1 (2 for the scene's texture), text mode, the state as found
// (refusal.js, probe.js).
// ctest: timeout 300
"use strict";
const { test } = require("node:test");
const { expectRefusal, dataFile } = require("./refusal");

const WILD = /: wildcards \(\* and \?\) cannot name a file$/;
const FIG1 = dataFile("FIG1.SCN").toString("latin1");
const LONG = `DATA\\${"X".repeat(59)}.SCN`;   // 69 characters
const CASES = [
  { args: "DATA\\*.SCN", names: "DATA\\*.SCN", why: WILD },
  { args: "DATA\\FIG?.SCN", names: "DATA\\FIG?.SCN", why: WILD },
  { args: "DATA\\FIG1.SCN /SHOT:T\\*.SCN", names: "T\\*.SCN", why: WILD },
  { args: "DATA\\FIG1.SCN /SHOT:KEEP?.SCN", names: "KEEP?.SCN", why: WILD },
  { args: "DATA\\FIG1.SCN /VIEW:V*.TXT", names: "V*.TXT", why: WILD },
  { args: "DATA\\FIG1.SCN /RECORD:T\\*.PCX", names: "T\\*.PCX", why: WILD },
  { args: "DATA\\FIG1.SCN /PLAY:*.RCR", names: "*.RCR", why: WILD },
  { args: "DATA\\FIG1.SCN /LOG:T\\K*.*", names: "T\\K*.*", why: WILD },
  { args: "DATA\\FIG1.SCN /SHOT:X.PCX.", names: "X.PCX.", why: /: not a DOS file name \(ends in a dot\)$/ },
  { args: "DATA\\FIG1.SCN /SHOT:A.B.C", names: "A.B.C", why: /: not a DOS file name \(more than one dot\)$/ },
  { args: "A.B.C", names: "A.B.C", why: /: not a DOS file name \(more than one dot\)$/ },
  { args: LONG, names: LONG, why: /: file name longer than 64 characters$/ },
  { args: `DATA\\FIG1.SCN /SHOT:${"Y".repeat(70)}.PCX`, names: `${"Y".repeat(70)}.PCX`, why: /: file name longer than 64 characters$/ },
  { args: "DATA\\WILDTEX.SCN", files: [{ path: "DATA/WILDTEX.SCN",
    contents: Buffer.from(FIG1.replace(/^texture 2 .*$/m, "texture 2 B*.PCX"), "latin1") }],
  names: "DATA\\WILDTEX.SCN:12", why: /: bad file name 'B\*\.PCX' \(8\.3 expected\)$/, level: 2 },
];

test("names", async (t) => {
  for (const c of CASES)
    await t.test(c.args, () => expectRefusal({ label: c.args.slice(0, 40), args: c.args, files: c.files,
      names: c.names, why: c.why, level: c.level ?? 1 }));
});

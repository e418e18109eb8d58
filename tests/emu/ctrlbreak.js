// ctrlbreak.js -- Ctrl-Break and Ctrl-C while the maze runs, and too little
// memory: each stops RAYCASTR with its message and errorlevel, text mode
// back, the shell going on, and a key typed at the next program reaching
// int 16h (int 9 was given back).
// ctest: timeout 150
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { keyAfter } = require("./refusal");
const { DRAWN } = require("./common");

const CTRL = 341, PAUSE = 284, C = 67;     // GLFW codes
// Held until the program's message shows the break was seen.
const chord = (key) => [DRAWN, { press: CTRL },
  { hold: key, shows: "stopped by Ctrl-Break", why: "Ctrl and the key reached the program's int 9" }, { release: CTRL }];

test("ctrlbreak", async (t) => {
  for (const [label, key] of [["Ctrl-Break", PAUSE], ["Ctrl-C", C]])
    await t.test(label, async () => {
      const r = await keyAfter(label, "", 5, chord(key));
      assert.equal(r.lines[0], "RAYCASTR: stopped by Ctrl-Break", `${label}: ${JSON.stringify(r.lines[0])}`);
    });
  await t.test("/RESERVE:600 (no memory left)", async () => {
    const r = await keyAfter("/RESERVE:600 (no memory left)", "/RESERVE:600", 8);
    assert.ok(/^RAYCASTR: memory: not enough free memory/.test(r.lines[0] ?? ""), `out of memory: ${JSON.stringify(r.lines)}`);
  });
});

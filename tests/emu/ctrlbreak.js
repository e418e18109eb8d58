// ctrlbreak.js -- Ctrl-Break and Ctrl-C while the maze runs, and too little
// memory: each stops RAYCASTR with its message and errorlevel, text mode
// back, the shell going on, and a key typed at the next program reaching
// int 16h (int 9 was given back).
"use strict";
const { test } = require("./common");
const { keyAfter } = require("./refusal");

const CTRL = 341, PAUSE = 284, C = 67;     // GLFW codes
const chord = (key) => [{ waitVideo: "640x400" }, { wait: 1000 }, { press: CTRL }, { wait: 100 },
  { press: key }, { wait: 150 }, { release: key }, { release: CTRL }];

test("ctrlbreak", async (check) => {
  for (const [label, key] of [["Ctrl-Break", PAUSE], ["Ctrl-C", C]]) {
    const r = await keyAfter(check, label, "", 5, chord(key));
    check(r.lines[0] === "RAYCASTR: stopped by Ctrl-Break", `${label}: ${JSON.stringify(r.lines[0])}`);
  }
  const r = await keyAfter(check, "/RESERVE:600 (no memory left)", "/RESERVE:600", 8);
  check(/^RAYCASTR: memory: not enough free memory/.test(r.lines[0] ?? ""), `out of memory: ${JSON.stringify(r.lines)}`);
});

// observed.js -- what the attack tests saw, case by case, for the table in
// docs/reliability.md: attack(label, input, body) runs body(run), where run
// is harness.run keeping the result, and notes the case with the errorlevel
// and console lines seen (after the title line) and pass or the failure.
// When the test process ends, its cases go to BUILD/reliability/<test>.json
// (BUILD: the directory of the EXE the test was given);
// tools/reliability/table.js writes the table from those files.
"use strict";
const fs = require("fs");
const path = require("path");
const { harness } = require("./common");

const TEST = path.basename(process.argv[1] ?? "test", ".js");
const cases = [];

async function attack(label, input, body) {
  let seen = null;
  const run = async (opts) => (seen = await harness.run(opts));
  const note = (result) => cases.push({ label, input, errorlevel: seen?.errorlevel ?? null,
    lines: seen?.lines ?? [], result });
  try {
    const r = await body(run);
    note("pass");
    return r;
  } catch (e) {
    note(`FAIL: ${String(e.message).split("\n")[0]}`);
    throw e;
  }
}

process.on("exit", () => {
  if (!cases.length || !process.argv[2]) return;
  const dir = path.join(path.dirname(path.resolve(process.argv[2])), "reliability");
  fs.mkdirSync(dir, { recursive: true });
  fs.writeFileSync(path.join(dir, `${TEST}.json`),
    JSON.stringify({ test: TEST, finished: new Date().toISOString(), cases }, null, 1) + "\n");
});

module.exports = { attack };

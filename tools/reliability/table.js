#!/usr/bin/env node
// table.js [BUILD_DIR] [DOC] -- the attack table of docs/reliability.md from
// what the emulator tests saw: every BUILD_DIR/reliability/<test>.json
// (tests/emu/observed.js writes one per test run) becomes a row of the
// summary and a table of its cases, written between the ATTACK TABLE
// markers of DOC.  Nothing in the table is typed by hand: run the tests
// (ctest -R 'emu_(badinput|badpcx|badargs|hostile|ctrlbreak|reserve|fault|critical)'),
// then this.
"use strict";
const fs = require("fs");
const path = require("path");

const cli = require("../harness/lib/cli");

const ROOT = path.join(__dirname, "../..");
const USAGE = `usage: node tools/reliability/table.js [BUILD_DIR] [DOC]
Writes the attack table of DOC (default docs/reliability.md) from
BUILD_DIR/reliability/*.json (default build/), which the emulator tests write:
  ctest -R 'emu_(badinput|badpcx|badargs|hostile|ctrlbreak|reserve|fault|critical)'`;
const { positionals } = cli.parse(USAGE, { positionals: [0, 2] });
const [build = path.join(ROOT, "build"), doc = path.join(ROOT, "docs/reliability.md")] = positionals;
const BEGIN = "<!-- ATTACK TABLE: written by node tools/reliability/table.js from build/reliability/*.json -->";
const END = "<!-- END OF ATTACK TABLE -->";

// Markdown cell: | escaped, control bytes (an ESC in a case's name) as \xNN.
const cell = (s) => String(s).replace(/\|/g, "\\|").replace(/[\x00-\x1f\x7f]/g,
  (c) => `\\x${c.charCodeAt(0).toString(16).toUpperCase().padStart(2, "0")}`);
// A code span for what the program printed or was given.
const code = (s) => (s === "" ? "" : `\`${cell(s).replace(/`/g, "'")}\``);

function section(runs) {
  const out = ["| test | inputs | passed | errorlevels seen | run finished (UTC) |", "|---|---|---|---|---|"];
  for (const r of runs) {
    const pass = r.cases.filter((c) => c.result === "pass").length;
    const levels = [...new Set(r.cases.map((c) => c.errorlevel))].sort((a, b) => a - b).join(", ");
    out.push(`| \`emu_${r.test}\` | ${r.cases.length} | ${pass} | ${levels} | ${r.finished.slice(0, 16).replace("T", " ")} |`);
  }
  const total = runs.reduce((n, r) => n + r.cases.length, 0);
  const passed = runs.reduce((n, r) => n + r.cases.filter((c) => c.result === "pass").length, 0);
  out.push(`| all | ${total} | ${passed} | | |`);
  for (const r of runs) {
    out.push("", `#### \`emu_${r.test}\``, "", "| case | arguments | errorlevel | console (after the title) | result |", "|---|---|---|---|---|");
    for (const c of r.cases) {
      const lines = c.lines.filter((l) => !/^RAYCASTR \d+\.\d+: /.test(l)); // the title line
      const shown = lines[0] === "Raycasting Performance"   // the report: its Memory and Frames
        ? ["the report:", ...lines.filter((l) => /^(Memory|Frames):/.test(l)).map(code)]
        : lines.map(code);
      out.push(`| ${cell(c.label)} | ${code(c.input)} | ${c.errorlevel ?? "none (no end)"} | ${shown.join("<br>")} | ${cell(c.result)} |`);
    }
  }
  return out.join("\n");
}

function main() {
  const dir = path.join(build, "reliability");
  const found = fs.existsSync(dir) ? fs.readdirSync(dir).filter((f) => f.endsWith(".json")).sort() : [];
  if (!found.length) cli.fail(USAGE, `no results in ${dir}: run the emulator tests first`);
  const runs = found.map((f) => JSON.parse(fs.readFileSync(path.join(dir, f), "utf8")));
  if (!fs.existsSync(doc)) cli.fail(USAGE, `no ${doc}`);
  const text = fs.readFileSync(doc, "utf8");
  const a = text.indexOf(BEGIN), b = text.indexOf(END);
  if (a < 0 || b < a) cli.fail(USAGE, `${doc} has no ATTACK TABLE markers`);
  fs.writeFileSync(doc, `${text.slice(0, a + BEGIN.length)}\n${section(runs)}\n${text.slice(b)}`);
  console.log(`${doc}: ${runs.length} tests, ${runs.reduce((n, r) => n + r.cases.length, 0)} cases`);
}

main();

// runnable.js -- the docs' runnable command blocks, run.  A fenced block
// right after a line `<!-- runnable -->` in README.md, HACKING.md or
// docs/*.md is a shell script run from the top of the tree (bash -euo
// pipefail), with `build/` meaning BUILD_DIR; it must exit 0.  Mark only
// quick blocks (seconds, no emulator), so that this test stays short.
//   node tests/docs/runnable.js BUILD_DIR
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const fs = require("fs");
const path = require("path");
const { spawnSync } = require("child_process");

const ROOT = path.resolve(__dirname, "../..");
const build = path.resolve(process.argv[2] || path.join(ROOT, "build"));
const MARK = "<!-- runnable -->";

// [{ file, line, script }] of every marked block.
function blocks() {
  const docs = ["README.md", "HACKING.md", ...fs.readdirSync(path.join(ROOT, "docs")).filter((n) => n.endsWith(".md")).map((n) => `docs/${n}`)];
  const found = [];
  for (const file of docs) {
    const lines = fs.readFileSync(path.join(ROOT, file), "utf8").split("\n");
    lines.forEach((l, i) => {
      if (l.trim() !== MARK) return;
      assert.match(lines[i + 1] ?? "", /^```(sh|bash)?$/, `${file}:${i + 1}: ${MARK} is followed by a fenced shell block`);
      const end = lines.findIndex((x, j) => j > i + 1 && x.startsWith("```"));
      assert.ok(end > 0, `${file}:${i + 2}: the block ends`);
      found.push({ file, line: i + 3, script: lines.slice(i + 2, end).join("\n") });
    });
  }
  return found;
}

test("docs: runnable blocks", async (t) => {
  const list = blocks();
  assert.ok(list.length > 0, "the docs mark at least one block runnable");
  for (const b of list) {
    await t.test(`${b.file}:${b.line}`, () => {
      const script = b.script.replace(/(^|[\s'"=])build\//gm, `$1${build}/`);
      const r = spawnSync("bash", ["-euo", "pipefail", "-c", script], { cwd: ROOT, encoding: "utf8", timeout: 120000 });
      assert.equal(r.status, 0, `${b.file}:${b.line} exits 0 (${r.status ?? r.signal}):\n${script}\n${r.stdout}${r.stderr}`);
    });
  }
});

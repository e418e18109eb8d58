// help.js -- every tool explains itself: each script under tools/ with a
// shebang line, and each one README.md, HACKING.md or docs/ tell users to
// run (`node tools/....js`, `tools/....sh|py`), must
//   - be executable and start with a shebang;
//   - answer --help and -h with its usage on stdout, nothing on stderr, exit 0;
//   - answer an unknown option with its usage on stderr, nothing on stdout,
//     exit 1, no stack trace, and without starting its work.
// The list is found here, not typed: a new tool is checked the day it lands.
//   node tests/tools/help.js
"use strict";
const { test } = require("node:test");
const assert = require("node:assert/strict");
const fs = require("fs");
const path = require("path");
const { spawnSync } = require("child_process");

const ROOT = path.resolve(__dirname, "../..");

function walk(dir) {
  return fs.readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    if (e.name === "node_modules" || e.name.startsWith(".")) return [];
    const p = path.join(dir, e.name);
    return e.isDirectory() ? walk(p) : [p];
  });
}

const hasShebang = (f) => fs.readFileSync(f).subarray(0, 2).toString() === "#!";

// Scripts the docs give as commands.
function named() {
  const docs = ["README.md", "HACKING.md", ...fs.readdirSync(path.join(ROOT, "docs")).filter((n) => n.endsWith(".md")).map((n) => `docs/${n}`)];
  const found = new Set();
  for (const d of docs) {
    const text = fs.readFileSync(path.join(ROOT, d), "utf8");
    for (const m of text.matchAll(/(?:\bnode |(?<![\w/.-]))(tools\/[\w/.-]+\.(?:js|sh|py))\b/g))
      if (/^node /.test(m[0]) || !m[1].endsWith(".js")) found.add(m[1]);
  }
  return [...found];
}

function tools() {
  const all = new Set(walk(path.join(ROOT, "tools")).filter(hasShebang).map((f) => path.relative(ROOT, f)));
  for (const n of named()) all.add(n);
  return [...all].sort();
}

const run = (tool, arg) => spawnSync(path.join(ROOT, tool), [arg], { cwd: ROOT, encoding: "utf8", timeout: 120000 });
const STACK = /^\s+at .+[:(]\d+|Traceback \(most recent call last\)|ERR_[A-Z_]+/m;

test("tools answer --help, -h and an unknown option", async (t) => {
  const list = tools();
  assert.ok(list.length >= 10, `found ${list.length} tools: ${list.join(" ")}`);
  console.log(`${list.length} tools: ${list.join(" ")}`);
  for (const tool of list) {
    await t.test(tool, () => {
      const file = path.join(ROOT, tool);
      assert.ok(fs.existsSync(file), `${tool} exists (the docs name it)`);
      assert.ok(hasShebang(file), `${tool} starts with #!`);
      assert.ok(fs.statSync(file).mode & 0o111, `${tool} is executable`);
      for (const flag of ["--help", "-h"]) {
        const r = run(tool, flag);
        assert.equal(r.status, 0, `${tool} ${flag}: exit ${r.status} (${r.signal ?? ""}${r.stderr.trim()})`);
        assert.match(r.stdout, /^usage: /m, `${tool} ${flag}: usage on stdout: ${JSON.stringify(r.stdout.slice(0, 200))}`);
        assert.equal(r.stderr, "", `${tool} ${flag}: nothing on stderr`);
      }
      const r = run(tool, "--no-such-option");
      assert.equal(r.status, 1, `${tool} --no-such-option: exit ${r.status} (${r.signal ?? ""}) = 1`);
      assert.match(r.stderr, /^usage: /m, `${tool} --no-such-option: usage on stderr: ${JSON.stringify(r.stderr.slice(0, 300))}`);
      assert.match(r.stderr, /no-such-option/, `${tool} --no-such-option: says which option`);
      assert.doesNotMatch(r.stderr, STACK, `${tool} --no-such-option: no stack trace`);
      assert.equal(r.stdout, "", `${tool} --no-such-option: nothing on stdout (no work started)`);
    });
  }
});

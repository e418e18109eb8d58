// cli.js -- the command line and the interrupt handling every Node tool
// under tools/ shares.
//   parse(usage, { options, positionals: [min, max] }) -> { values, positionals }
//     util.parseArgs (strict) plus -h/--help: usage on stdout, exit 0; an
//     unknown option, a missing value or a wrong number of arguments: the
//     reason and usage on stderr, exit 1, before any work starts.
//   fail(usage, message): the same refusal for a check the tool makes itself.
//   onInterrupt(fn): fn runs once on SIGINT or SIGTERM (and at exit), so a
//     tool's emulators, Xvfb displays and tmux servers end with it; the
//     process then exits 130 (SIGINT) or 143 (SIGTERM).
//   run(command, args, spawnOptions) -> promise of the exit status: a child
//     process that gets SIGTERM when this one is interrupted.
//   output(command, args, spawnOptions) -> promise of its stdout (its stderr
//     passed on); the same child, refused unless it exits 0.
"use strict";
const path = require("path");
const { parseArgs } = require("util");
const { spawn } = require("child_process");

const tool = () => path.basename(process.argv[1] || "tool");

function fail(usage, message) {
  process.stderr.write(`${tool()}: ${message}\n${usage.trimEnd()}\n`);
  process.exit(1);
}

function parse(usage, { options = {}, positionals: [min, max] = [0, 0] } = {}) {
  let r;
  try {
    r = parseArgs({ options: { ...options, help: { type: "boolean", short: "h" } }, allowPositionals: max > 0, strict: true });
  } catch (e) {
    fail(usage, e.message.replace(/\. To specify a positional.*$/s, ""));
  }
  if (r.values.help) {
    process.stdout.write(`${usage.trimEnd()}\n`);
    process.exit(0);
  }
  delete r.values.help;
  const n = r.positionals.length;
  if (n < min || n > max) fail(usage, `${n} argument${n === 1 ? "" : "s"} given, ${min === max ? min : `${min} to ${max}`} wanted`);
  return { values: r.values, positionals: r.positionals };
}

const cleanups = new Set();
let installed = false;

function runCleanups() {
  for (const fn of [...cleanups]) {
    cleanups.delete(fn);
    try { fn(); } catch { /* the others still run */ }
  }
}

// Returns a function that removes fn again (when its run ended normally).
function onInterrupt(fn) {
  if (!installed) {
    installed = true;
    for (const [sig, code] of [["SIGINT", 130], ["SIGTERM", 143]])
      process.on(sig, () => { process.stderr.write(`${tool()}: ${sig}, stopping\n`); runCleanups(); process.exit(code); });
    process.on("exit", runCleanups);
  }
  cleanups.add(fn);
  return () => cleanups.delete(fn);
}

function run(command, args, opts = {}) {
  return new Promise((resolve, reject) => {
    const child = spawn(command, args, opts);
    const forget = onInterrupt(() => child.kill("SIGTERM"));
    child.on("error", (e) => { forget(); reject(e); });
    child.on("exit", (code, signal) => { forget(); resolve(signal ? 128 : code); });
  });
}

async function output(command, args, opts = {}) {
  const chunks = [];
  const status = await new Promise((resolve, reject) => {
    const child = spawn(command, args, { ...opts, stdio: ["ignore", "pipe", "inherit"] });
    const forget = onInterrupt(() => child.kill("SIGTERM"));
    child.stdout.on("data", (d) => chunks.push(d));
    child.on("error", (e) => { forget(); reject(e); });
    child.on("close", (code, signal) => { forget(); resolve(signal ? 128 : code); });
  });
  if (status !== 0) throw new Error(`${path.basename(command)} ${args.join(" ")}: exit ${status}`);
  return Buffer.concat(chunks).toString("utf8");
}

module.exports = { parse, fail, onInterrupt, run, output };

#!/usr/bin/env node
// playback -- the recorded-demo goldens.  tests/golden/play/DEMO.RCR is a
// walk through the demo maze recorded with RAYCASTR /RECORD (759 frames);
// played back with /PLAY /DUMP:50 /LOG it must give
//   host    the committed dumps tests/golden/play/D*.PCX (raycastr-host)
//   dos     the same dumps and the same log in an emulator (--emulator
//           dosbox-x|dosbox074, --extra "/C"), and every dump must equal
//           raycastr-host's /SHOT of the POV the log gives for its frame
//           (the face box aside: the dump's face follows the game's ticks)
//   update  re-make the dumps with raycastr-host and list what changed
// Mismatches write diff pages under --out (default build/playback-diff).
"use strict";
const fs = require("fs");
const os = require("os");
const path = require("path");
const { execFileSync } = require("child_process");
const harness = require("../lib");
const { goldenArgs, OPTIONS } = require("../lib/goldenargs");
const { writeDiffPage } = require("../lib/diffpage");
const { inBox } = require("../lib/screen");
const { geometry } = require("../lib/layout");

const ROOT = path.resolve(__dirname, "../../..");
const PLAY = path.join(ROOT, "tests/golden/play");
const EVERY = 50;
const USAGE = `usage: node tools/harness/bin/playback.js host|dos|update [options]
  host    raycastr-host's playback of tests/golden/play/DEMO.RCR against its dumps
  dos     the same in an emulator, and each dump against the host's /SHOT
  update  re-make the dumps with raycastr-host, list what changed
${OPTIONS} (default build/playback-diff)`;
const ARGS = (rec) => [`/PLAY:${rec}`, `/DUMP:${EVERY}`, "/LOG:PLAY.LOG"];

// raycastr-host takes DOS-style switches, so paths are relative to its cwd.
function host(o, args, cwd) {
  execFileSync(o.host, args.map((a) => a.replace("@ROOT", path.relative(cwd, ROOT))), { cwd, stdio: ["ignore", "pipe", "inherit"] });
}

function dumps(files) {
  return Object.fromEntries(Object.entries(files).filter(([n]) => /^D\d{7}\.PCX$/.test(n)).sort());
}

function playHost(o) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "play-"));
  host(o, ["@ROOT/data/DEMO.SCN", ...ARGS("@ROOT/tests/golden/play/DEMO.RCR")], dir);
  const files = Object.fromEntries(fs.readdirSync(dir).map((n) => [n, fs.readFileSync(path.join(dir, n))]));
  return { dumps: dumps(files), log: files["PLAY.LOG"] };
}

async function playDos(o) {
  const r = await harness.run({
    exe: o.exe, data: o.data, emulator: o.emulator, cycles: "fixed 50000", timeoutMs: 120000,
    args: `DATA\\DEMO.SCN ${ARGS("DEMO.RCR").join(" ")} ${o.extra}`,
    files: [{ path: "DEMO.RCR", contents: fs.readFileSync(path.join(PLAY, "DEMO.RCR")) }],
    readFiles: ["PLAY.LOG", ...Object.keys(golden())],
  });
  if (r.errorlevel !== 0) throw new Error(`errorlevel ${r.errorlevel}: ${r.lines.join(" / ")}`);
  return { dumps: dumps(r.files), log: r.files["PLAY.LOG"] };
}

function golden() {
  return Object.fromEntries(fs.readdirSync(PLAY).filter((n) => /^D\d{7}\.PCX$/.test(n)).sort()
    .map((n) => [n, fs.readFileSync(path.join(PLAY, n))]));
}

// One check line; a differing frame gets a diff page (`ignored` pixels aside).
function same(o, check, label, want, got, ignored) {
  const e = harness.decodePcx(want), a = harness.decodePcx(got);
  const differ = e.indices.some((v, i) => v !== a.indices[i] && !(ignored && ignored(i)));
  const page = differ ? writeDiffPage(o.out, label.replace(/\W+/g, "_"), e, a,
    { same: (i) => e.indices[i] === a.indices[i], ignored }).page : "";
  check(!differ, `${label}${differ ? `: differs, see ${page}` : ""}`);
}

// raycastr-host /SHOT at the POV the log gives for each dumped frame.
function shotsOfLog(o, log, names) {
  const pov = Object.fromEntries(log.toString().trim().split("\n").map((l) => { const [f, x, y, d] = l.split(" "); return [f, `${x},${y},${d}`]; }));
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "playshot-"));
  return names.map((n) => {
    host(o, ["@ROOT/data/DEMO.SCN", `/POV:${pov[String(Number(n.slice(1, 8)))]}`, `/SHOT:${n}`], dir);
    return fs.readFileSync(path.join(dir, n));
  });
}

async function main() {
  const { mode, o } = goldenArgs(ROOT, "playback-diff", USAGE);
  const t0 = Date.now();
  const failures = [];
  const check = (ok, what) => { console.log(`${ok ? "ok  " : "FAIL"} ${what}`); if (!ok) failures.push(what); };
  if (mode === "update") {
    const got = playHost(o), old = golden();
    for (const [n, buf] of Object.entries(got.dumps)) {
      console.log(`${old[n] && old[n].equals(buf) ? "unchanged" : "CHANGED  "} ${n}`);
      fs.writeFileSync(path.join(PLAY, n), buf);
    }
    return;
  }
  const want = golden(), names = Object.keys(want);
  check(names.length >= 15, `${names.length} golden dumps (every ${EVERY}th of the recording's frames)`);
  const got = mode === "host" ? playHost(o) : await playDos(o);
  check(Object.keys(got.dumps).join() === names.join(), `the same ${names.length} frames were dumped`);
  for (const n of names) if (got.dumps[n]) same(o, check, `${mode} ${n} = golden`, want[n], got.dumps[n]);
  if (mode === "dos") {
    const ref = playHost(o);
    check(ref.log.equals(got.log), "the POV log equals raycastr-host's playback of the same recording");
    const { screen, face: box } = geometry(o.exe), face = inBox(screen.w, 1, box);
    shotsOfLog(o, got.log, names).forEach((shot, i) => same(o, check, `${names[i]} = host /SHOT of its logged POV`, shot, want[names[i]], face));
  }
  console.log(`playback ${mode} ${o.extra}: ${failures.length ? "FAILED" : "passed"} in ${((Date.now() - t0) / 1000).toFixed(1)} s wall`);
  process.exitCode = failures.length ? 1 : 0;
}

main().catch((e) => { console.error(e.message); process.exitCode = 1; });

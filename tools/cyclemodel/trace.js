// trace.js -- runs RAYCASTR.EXE under Debian's dosbox-debug (DOSBox 0.74
// with the curses debugger) and streams its CPU log into an Aggregator.
//
// The debugger wants a terminal, so DOSBox runs inside a private tmux server
// (its own socket, killed at the end) and gets its commands as typed keys:
//   debug RAYCASTR.EXE ...   (autoexec: stops at the program's entry)
//   BP cs:render_frame       once-a-frame breakpoint, from the link map
//   (F11) F5 x (skip+1)      run to the (skip+1)-th render_frame after the
//                            start-up's: one step off the breakpoint, then F5,
//                            each stop waited for
//   BPDEL * / LOGL FFFFFFF   log every instruction from there on
// LOGCPU.TXT is a named pipe (DOSBox writes it in its working directory), so
// the trace is aggregated as it is written and never stored.  Reading stops
// at the wanted number of frame marks and the tmux server is killed.
"use strict";
const fs = require("fs");
const os = require("os");
const path = require("path");
const readline = require("readline");
const { execFileSync, spawnSync } = require("child_process");
const { driveFiles } = require("../harness/lib/files");
const { Aggregator, parseLine } = require("./aggregate");
const { onInterrupt } = require("../harness/lib/cli");
const { dosboxConf } = require("../harness/lib/dosboxconf");

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const LOGL = "LOGL FFFFFFF";   // the debugger's log of the next 268,435,455 instructions
const LIVE = new Map();   // tmux socket -> { fifo, pid } of each trace still running, for killAll

// Ends every trace this process started (its own tmux servers only); also
// on SIGINT/SIGTERM (cli.js), since a tmux server outlives its client.
function killAll() { for (const [sock, t] of LIVE) end(sock, t); }

function haveDosboxDebug() {
  return spawnSync("sh", ["-c", "command -v dosbox-debug && command -v tmux"]).status === 0;
}

// opts: exe, data, args ("/BENCH" or "/BENCH /C"), map (readMap), mode
// "startup" (entry to the first frame), "frames" (skip frames, then
// `frames` whole frames) or "sample" (`frames` whole frames: the skip-th,
// then every `every`-th after it, the frames between run untraced),
// onProgress(lines).  Resolves to the Aggregator; agg.frameList holds each
// whole frame traced (its `index`: render_frame calls before it).
async function trace({ exe, data, args, map, mode, skip = 0, frames = 1, every = 1, timeoutMs = 1800000, onProgress }) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "cyclemodel-"));
  const sock = `cyclemodel-${process.pid}-${path.basename(dir)}`;
  // A tmux client never waits long: a signal (cli.js) is handled only
  // between calls.
  const tmux = (...a) => execFileSync("tmux", ["-L", sock, ...a], { encoding: "utf8", timeout: 30000 });
  const live = { fifo: path.join(dir, "LOGCPU.TXT"), pid: 0 };
  LIVE.set(sock, live);
  const forget = onInterrupt(() => end(sock, live));
  try {
    for (const f of driveFiles(exe, data)) {
      fs.mkdirSync(path.dirname(path.join(dir, f.path)), { recursive: true });
      fs.writeFileSync(path.join(dir, f.path), f.contents);
    }
    const program = path.basename(exe).toUpperCase();
    fs.writeFileSync(path.join(dir, "dbg.conf"), dosboxConf({ cputype: "386", cycles: "fixed 3000", quiet: true,
      autoexec: [`mount c "${dir}"`, "c:", `debug ${program} ${args}`] }));
    execFileSync("mkfifo", [path.join(dir, "LOGCPU.TXT")]);
    tmux("new-session", "-d", "-x", "200", "-y", "50", "-s", "t",
      `cd '${dir}' && SDL_VIDEODRIVER=dummy SDL_AUDIODRIVER=dummy exec dosbox-debug -conf dbg.conf`);
    live.pid = Number(tmux("display-message", "-p", "#{pid}"));
    // Stopped at the entry: the register overview shows the program's CS.
    let screen = "", progCS = null;
    for (const t0 = Date.now(); Date.now() - t0 < 30000; await sleep(200)) {
      screen = tmux("capture-pane", "-p", "-t", "t");
      const m = screen.match(/CS=([0-9A-F]{4}) +EIP=00000000/);
      if (m && screen.includes("TYPE HELP")) { progCS = parseInt(m[1], 16); break; }
    }
    if (progCS === null) throw new Error(`dosbox-debug did not stop at the entry:\n${screen}`);
    const agg = new Aggregator({ map, progCS });
    if (agg.markAddr === null) throw new Error("no render_frame in the link map");
    const seg = progCS.toString(16).toUpperCase().padStart(4, "0");
    const keys = (...k) => tmux("send-keys", "-t", "t", ...k);
    const line = (text) => { keys("-l", text); keys("Enter"); };
    // A new log once the debugger has stopped where the last one ran out.
    const resume = async () => {
      for (const t0 = Date.now(); tmux("capture-pane", "-p", "-t", "t").includes("(Running)"); await sleep(100))
        if (Date.now() - t0 > 60000) throw new Error("dosbox-debug did not stop when its log ran out");
      line(LOGL);
    };
    const bp = `BP ${seg}:${agg.markAddr.toString(16).toUpperCase()}`;
    if (mode === "sample") {
      await sample({ fifo: path.join(dir, "LOGCPU.TXT"), agg, tmux, keys, line, bp, skip, frames, every, timeoutMs });
      return agg;
    }
    const reading = read(path.join(dir, "LOGCPU.TXT"), agg, { mode, frames, onProgress, resume }, timeoutMs);
    line(bp);
    if (mode === "frames") {
      // each stop checked at render_frame's own address, as sample's are
      const atBp = new RegExp(`CS=${seg} +EIP=${agg.markAddr.toString(16).toUpperCase().padStart(8, "0")}`);
      for (let i = 0; i <= skip; i++) await nextFrame(tmux, keys, i > 0, atBp);
      line("BPDEL *");
    }
    line(LOGL);
    await reading;
    return agg;
  } finally {
    end(sock, live);
    LIVE.delete(sock);
    forget();
    fs.rmSync(dir, { recursive: true, force: true });
  }
}

// Ends a trace: its tmux server (and with it the dosbox-debug in its pane;
// by pid, so no tmux client waits on a busy server), then the pipe's pending
// open, if DOSBox never opened it for writing: a reader's open() blocks in a
// worker thread until a writer comes, and the process could not exit while
// it waits.
function end(sock, { fifo, pid }) {
  if (pid) try { process.kill(pid, "SIGTERM"); } catch { /* already gone */ }
  else spawnSync("tmux", ["-L", sock, "kill-server"], { timeout: 10000 });
  try {
    fs.closeSync(fs.openSync(fifo, fs.constants.O_WRONLY | fs.constants.O_NONBLOCK));
  } catch { /* no reader waiting (ENXIO), or no pipe yet */ }
}

// Runs to the next stop at the breakpoint and waits for it: the cycle
// count in the register overview has moved by more than F11's one step
// (a frame is about 100,000) and it no longer says "(Running)".  F5 from the breakpoint's own address leaves that breakpoint
// off until some later event, so a plain F5 passed one render_frame or two
// depending on the build's cycles a frame (two builds' windows were frames
// apart); one instruction stepped first (F11) makes every F5 stop at the
// very next frame.
// One step (F11) off render_frame's first instruction, where the debugger
// stands: a breakpoint the debugger last stopped at is passed once without
// stopping the next time it is met ("ignore once"), and a breakpoint set
// anew after BPDEL can be that same object, so the step clears it before the
// breakpoint is deleted.  The step runs render_frame's `push ebp`, which
// the sampled frame's log therefore does not hold (a few clocks a frame).
async function stepOff(tmux, keys, atBp) {
  for (let i = 0; i < 3; i++) {
    keys("F11");
    for (const t0 = Date.now(); Date.now() - t0 < 5000; await sleep(20))
      if (!atBp.test(tmux("capture-pane", "-p", "-t", "t"))) return;
  }
  throw new Error("dosbox-debug did not step off render_frame");
}

async function nextFrame(tmux, keys, atBreakpoint, at) {
  const cycles = (screen) => (screen.match(/ESP=[0-9A-F]{8} +(\d+)/) || [])[1];
  const before = cycles(tmux("capture-pane", "-p", "-t", "t"));
  if (atBreakpoint) keys("F11");
  keys("F5");
  for (const t0 = Date.now(); Date.now() - t0 < 60000; await sleep(10)) {
    const screen = tmux("capture-pane", "-p", "-t", "t");
    const now = cycles(screen);
    if (now && Number(now) - Number(before || 0) > 1000 && !screen.includes("(Running)") && (!at || at.test(screen))) return; // not F11's step
  }
  throw new Error("dosbox-debug did not stop at the breakpoint within a minute");
}

const until = async (what, ok, ms = 60000) => {
  for (const t0 = Date.now(); !ok(); await sleep(50)) if (Date.now() - t0 > ms) throw new Error(`dosbox-debug: ${what} within ${ms / 1000} s`);
};

// One log of at most `count` instructions (LOGL takes hex) into the pipe:
// each line to onLine until the debugger closes it when the count runs out.
// The line it stops at is logged but not run, so it comes again first in the
// next log: `skipFirst` drops it.
async function logSession({ fifo, line, count, skipFirst, onLine, timeoutMs }) {
  const stream = fs.createReadStream(fifo, { highWaterMark: 1 << 20 });
  const rl = readline.createInterface({ input: stream, crlfDelay: Infinity });
  const timer = setTimeout(() => stream.destroy(new Error(`a log of ${count} instructions took over ${timeoutMs / 1000} s`)), timeoutMs);
  line(`LOGL ${count.toString(16).toUpperCase()}`);
  let first = true, last = null, n = 0;
  try {
    for await (const text of rl) {
      if (first && skipFirst !== null && text === skipFirst) { first = false; continue; }
      first = false;
      last = text;
      n++;
      onLine(text);
    }
  } finally { clearTimeout(timer); rl.close(); stream.destroy(); }
  if (n === 0) throw new Error(`a log of ${count} instructions came back empty`);
  return last;
}

// Mode "sample": frames skip, skip + every, ... (`frames` of them), each
// logged whole from its render_frame to the next.  The debugger's log only
// ends when its count runs out, so each frame gets a log a little longer
// than the last frame traced (and another if that was not enough); the
// debugger then stops where the count ran out, and the breakpoint at
// render_frame, passed as many times as frames remain to the next sampled
// one, brings it there with the log off (those frames run at the
// emulator's speed).  The frame marks are counted in the log itself, so a
// frame is never skipped or traced twice; a short log fails loudly.
async function sample({ fifo, agg, tmux, keys, line, bp, skip, frames, every, timeoutMs }) {
  const markPrefix = `${agg.progCS.toString(16).toUpperCase().padStart(4, "0")}:${agg.markAddr.toString(16).toUpperCase().padStart(8, "0")}`;
  const stopped = () => !tmux("capture-pane", "-p", "-t", "t").includes("(Running)");
  // The register overview at the breakpoint (a stale screen shows another EIP).
  const atBp = new RegExp(`CS=${markPrefix.slice(0, 4)} +EIP=${markPrefix.slice(5)}`);
  let at = -1, atMark = false, lastLine = null, count = 0x10000;
  line(bp);
  for (let k = 0; k < frames; k++) {
    const target = skip + k * every;
    if (target < at || (target === at && !atMark)) throw new Error(`frame ${target} passed (at ${at})`);
    for (let i = 0, n = target - at; i < n; i++) await nextFrame(tmux, keys, atMark || i > 0, atBp);
    at = target;
    lastLine = null;
    await stepOff(tmux, keys, atBp);
    line("BPDEL *");
    // Log until this frame's end: the next render_frame in the log.
    let inFrame = true, marks = 1, size = 0;
    while (inFrame) {
      lastLine = await logSession({ fifo, line, count, skipFirst: lastLine, timeoutMs, onLine: (text) => {
        const isMark = text.startsWith(markPrefix);
        if (isMark) marks++;
        else if (size === 0 && !text.startsWith(markPrefix.slice(0, 5)))
          throw new Error(`the log of frame ${target} does not start in render_frame: ${text.slice(0, 40)}`);
        if (!inFrame) return;
        const ins = parseLine(text);
        if (!ins) return;
        if (isMark && marks > 1) { agg.endFrame(ins, target); inFrame = false; return; }
        if (isMark) agg.frame.mark = text;
        agg.feed(ins);
        size++;
      } });
      await until("stop when its log ran out", stopped);
    }
    count = Math.ceil(size * 1.05) + 2048;
    at = target + marks - 1;
    if (process.env.CYCLEMODEL_DEBUG) console.error(`frame ${target}: ${marks} marks, ${size} lines; stopped at ${lastLine.slice(0, 13)}; screen ${(tmux("capture-pane", "-p", "-t", "t").match(/CS=\S+ +EIP=\S+/) || [])[0]}`);
    atMark = lastLine.startsWith(markPrefix);
    line(bp);
  }
  if (agg.frameList.length !== frames) throw new Error(`traced ${agg.frameList.length} frames of ${frames}`);
}

// Feeds the pipe's lines to agg until the window is complete: startup ends at
// the first frame mark (the breakpoint also pauses the log there); frames
// mode starts at a mark and ends at the (frames+1)-th.  The debugger closes
// the log when its instruction count runs out (a whole /C walk is more than
// one LOGL): then `resume` is called, which starts a new log into the same
// pipe, and reading goes on from the instruction where the last one stopped.
// A log that ends and cannot be resumed is an error, never a shorter window.
function read(fifo, agg, { mode, frames, onProgress, resume }, timeoutMs) {
  return new Promise((resolve, reject) => {
    let n = 0, done = false, stream = null, rl = null, resumes = 0;
    const timer = setTimeout(() => finish(new Error(`trace timed out after ${n} lines`)), timeoutMs);
    const finish = (err) => {
      if (done) return;
      done = true;
      clearTimeout(timer);
      clearInterval(stall);
      rl.close();
      stream.destroy();
      err ? reject(err) : resolve();
    };
    // The log stops coming if the program ends first (a skip past the walk's
    // end): fail after a minute of silence rather than wait for the timeout.
    let last = Date.now();
    const stall = setInterval(() => { if (n && Date.now() - last > 60000) finish(new Error(`the log stalled after ${n} lines`)); }, 5000);
    const open = () => {
      stream = fs.createReadStream(fifo, { highWaterMark: 1 << 20 });
      rl = readline.createInterface({ input: stream, crlfDelay: Infinity });
      rl.on("line", onLine);
      rl.on("close", onClose);
      stream.on("error", finish);
    };
    const onLine = (text) => {
      last = Date.now();
      if (done) return;
      const ins = parseLine(text);
      if (!ins) return;
      const isMark = ins.cs === agg.progCS && ins.ip === agg.markAddr;
      // A window starts at its first mark: an interrupt taken as the log
      // starts runs first, and its instructions are no frame.
      if (mode === "frames" && !isMark && agg.marks === 0) return;
      if (mode === "startup" && isMark) { agg.finish(); return finish(); }
      if (mode === "frames" && isMark && agg.marks === frames) { agg.finish(); return finish(); }
      agg.feed(ins);
      if (++n % 200000 === 0 && onProgress) onProgress(n);
    };
    const onClose = () => {
      if (done) return;
      if (!resume || !n || ++resumes > 64) return finish(new Error(`the log ended after ${n} lines (${agg.marks} frame marks)`));
      console.error(`cyclemodel: the log ended after ${n} lines (${agg.marks} frame marks); resuming it`);
      open();
      resume().catch(finish);
    };
    open();
  });
}

module.exports = { trace, haveDosboxDebug, killAll };

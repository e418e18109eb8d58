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
const { execFile, execFileSync, spawnSync } = require("child_process");
const { driveFiles } = require("../harness/lib/files");
const { Aggregator, parseLine } = require("./aggregate");
const { onInterrupt } = require("../harness/lib/cli");
const { dosboxConf } = require("../harness/lib/dosboxconf");

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const LIVE = new Map();   // tmux socket -> { fifo, pid } of each trace still running, for killAll

// Ends every trace this process started (its own tmux servers only); also
// on SIGINT/SIGTERM (cli.js), since a tmux server outlives its client.
function killAll() { for (const [sock, t] of LIVE) end(sock, t); }

function haveDosboxDebug() {
  return spawnSync("sh", ["-c", "command -v dosbox-debug && command -v tmux"]).status === 0;
}

// opts: exe, data, args ("/BENCH" or "/BENCH /C"), map (readMap), mode
// "startup" (entry to the first frame) or "frames" (skip frames, then
// `frames` whole frames), onProgress(lines).  Resolves to the Aggregator.
async function trace({ exe, data, args, map, mode, skip = 0, frames = 1, timeoutMs = 1800000, onProgress }) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "cyclemodel-"));
  const sock = `cyclemodel-${process.pid}-${path.basename(dir)}`;
  // tmux commands run asynchronously, so that SIGINT/SIGTERM (cli.js) are
  // handled while one waits for its server.
  const tmux = (...a) => new Promise((resolve, reject) => execFile("tmux", ["-L", sock, ...a], { encoding: "utf8", timeout: 30000 },
    (e, out) => (e ? reject(new Error(`tmux ${a[0]}: ${e.message}`)) : resolve(out))));
  const live = { fifo: path.join(dir, "LOGCPU.TXT"), pid: 0 }, fifo = live.fifo;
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
    execFileSync("mkfifo", [fifo]);
    await tmux("new-session", "-d", "-x", "200", "-y", "50", "-s", "t",
      `cd '${dir}' && SDL_VIDEODRIVER=dummy SDL_AUDIODRIVER=dummy exec dosbox-debug -conf dbg.conf`);
    live.pid = Number(await tmux("display-message", "-p", "#{pid}"));
    // Stopped at the entry: the register overview shows the program's CS.
    let screen = "", progCS = null;
    for (const t0 = Date.now(); Date.now() - t0 < 30000; await sleep(200)) {
      screen = await tmux("capture-pane", "-p", "-t", "t");
      const m = screen.match(/CS=([0-9A-F]{4}) +EIP=00000000/);
      if (m && screen.includes("TYPE HELP")) { progCS = parseInt(m[1], 16); break; }
    }
    if (progCS === null) throw new Error(`dosbox-debug did not stop at the entry:\n${screen}`);
    const agg = new Aggregator({ map, progCS });
    if (agg.markAddr === null) throw new Error("no render_frame in the link map");
    const seg = progCS.toString(16).toUpperCase().padStart(4, "0");
    const keys = (...k) => tmux("send-keys", "-t", "t", ...k);
    const line = async (text) => { await keys("-l", text); await keys("Enter"); };
    const reading = read(fifo, agg, { mode, frames, onProgress }, timeoutMs);
    await line(`BP ${seg}:${agg.markAddr.toString(16).toUpperCase()}`);
    if (mode === "frames") {
      for (let i = 0; i <= skip; i++) await nextFrame(tmux, keys, i > 0);
      await line("BPDEL *");
    }
    await line("LOGL FFFFFFF");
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
async function nextFrame(tmux, keys, atBreakpoint) {
  const cycles = (screen) => (screen.match(/ESP=[0-9A-F]{8} +(\d+)/) || [])[1];
  const before = cycles(await tmux("capture-pane", "-p", "-t", "t"));
  if (atBreakpoint) await keys("F11");
  await keys("F5");
  for (const t0 = Date.now(); Date.now() - t0 < 60000; await sleep(10)) {
    const screen = await tmux("capture-pane", "-p", "-t", "t");
    const now = cycles(screen);
    if (now && Number(now) - Number(before || 0) > 1000 && !screen.includes("(Running)")) return; // not F11's step
  }
  throw new Error("dosbox-debug did not stop at the breakpoint within a minute");
}

// Feeds the pipe's lines to agg until the window is complete: startup ends at
// the first frame mark (the breakpoint also pauses the log there); frames
// mode starts at a mark and ends at the (frames+1)-th.
function read(fifo, agg, { mode, frames, onProgress }, timeoutMs) {
  return new Promise((resolve, reject) => {
    const stream = fs.createReadStream(fifo, { highWaterMark: 1 << 20 });
    const rl = readline.createInterface({ input: stream, crlfDelay: Infinity });
    let n = 0, done = false;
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
    rl.on("line", (text) => {
      last = Date.now();
      if (done) return;
      const ins = parseLine(text);
      if (!ins) return;
      const isMark = ins.cs === agg.progCS && ins.ip === agg.markAddr;
      if (mode === "startup" && isMark) { agg.finish(); return finish(); }
      if (mode === "frames" && isMark && agg.marks === frames) { agg.finish(); return finish(); }
      agg.feed(ins);
      if (++n % 200000 === 0 && onProgress) onProgress(n);
    });
    rl.on("close", () => finish(done ? null : new Error(`the log ended after ${n} lines`)));
    stream.on("error", finish);
  });
}

module.exports = { trace, haveDosboxDebug, killAll };

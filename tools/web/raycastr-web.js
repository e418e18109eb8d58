// raycastr-web.js -- the page's front end: boots RAYCASTR.EXE and DATA\ in
// DOSBox-X (npm "emulators" 8.4.2, the same core the harness runs under
// Node) in a Web Worker, draws its frames on the canvas, forwards the keys
// typed into the canvas, and shows the program's output (the ESC report, the
// /? list) as text in the canvas's place once it has ended.
//
// Everything comes from this folder (files.json lists it): emulators/ holds
// the emulator, dos/DRIVE.ZIP the drive C: exactly as dosbox.conf mounts it
// (RAYCASTR.EXE and DATA\, zipped at build time), dos/DATA/*.SCN the scenes
// for the chooser, and dos/DOSBOX.CONF the project's dosbox.conf, used as it
// is except for the program line of [autoexec], which gets the chosen scene
// and switches, and the boot settings below.
//
// Start-up is the page's main cost, so this script runs from <head>, before
// the page is parsed, and starts at once what takes long: the emulator's
// .wasm is fetched and compiled while it streams in, its worker script and
// the drive are fetched alongside.  Each step is a performance mark
// (MARKS); "raycastr:first-picture" is the program's first frame on the
// canvas.  window.raycastr is for scripts (tests/emu/web.js): the state, the
// marks, the frames painted, the video sizes seen, the emulator's own
// screenshot, the console and the program's output.
"use strict";
(function () {
  const MARKS = ["wasm-compiled", "drive-fetched", "emulator-started", "program-started", "first-picture", "ended"];
  const mark = (name) => performance.mark("raycastr:" + name);
  const progress = { wasmBytes: 0, wasmTotal: 0, step: "Fetching the emulator" };

  // Fetches that do not wait for the page.
  const fetched = (url) => fetch(url).then((r) => (r.ok ? r : Promise.reject(new Error(`${url}: ${r.status} ${r.statusText}`))));
  const manifestP = fetched("files.json").then((r) => r.json());
  const confP = fetched("dos/DOSBOX.CONF").then((r) => r.text());
  const driveP = fetched("dos/DRIVE.ZIP").then((r) => r.arrayBuffer()).then((b) => { mark("drive-fetched"); return new Uint8Array(b); });
  const workerP = fetched("emulators/wdosbox-x.js").then((r) => r.blob()).then((b) => URL.createObjectURL(b));
  const wasmP = WebAssembly.compileStreaming(fetched("emulators/wdosbox-x.wasm").then(counted))
    .then((m) => { mark("wasm-compiled"); return m; });
  for (const p of [manifestP, confP, driveP, workerP, wasmP]) p.catch(() => {});

  // The .wasm's response with its bytes counted for the progress line, still
  // a stream (and still application/wasm) so that it compiles as it arrives.
  function counted(r) {
    progress.wasmTotal = Number(r.headers.get("Content-Length")) || 0;
    const count = new TransformStream({
      transform(chunk, out) { progress.wasmBytes += chunk.byteLength; out.enqueue(chunk); },
    });
    return new Response(r.body.pipeThrough(count), { headers: { "Content-Type": "application/wasm" } });
  }

  // emulators.js keeps its compiled modules in window.compiled by name and
  // compiles only what is missing there (8.4.2's loadWasmModuleBrowser); a
  // worker needs only the WebAssembly.Module (it instantiates it itself).
  window.compiled = {
    WDOSBOXX: wasmP.then((wasmModule) => ({
      wasmModule,
      instantiate: () => Promise.reject(new Error("the page runs DOSBox-X in a worker only")),
    })),
  };
  window.compiled.WDOSBOXX.catch(() => {});

  const api = {
    state: "loading",           // loading -> running (mode 13h) -> quit, or loading -> quit, or error
    error: null,
    frameSizes: [],              // every [width, height] the emulator set
    frames: 0,                   // frame updates received from the emulator
    painted: [],                 // performance.now() of each program frame put on the canvas
    command: "",                 // the program line run from [autoexec]
    scenes: [],                  // [{file, title, effects}] as the chooser lists them
    ci: null,
    progress,
    marks: () => Object.fromEntries(MARKS.map((m) => [m, performance.getEntriesByName("raycastr:" + m)[0]?.startTime ?? null])),
    console: () => cleanText(raw),
    report: () => reportOf(cleanText(raw)),
    // The emulator's own RGBA screen (not the canvas): base64, so it crosses
    // into a test script unchanged.
    async screenshot() {
      const img = await api.ci.screenshot();
      return { width: img.width, height: img.height, data: base64(img.data) };
    },
  };
  window.raycastr = api;
  let raw = "";

  // KeyboardEvent.code -> the GLFW key codes the emulator takes.
  const KEYS = {
    Escape: 256, Enter: 257, NumpadEnter: 335, Tab: 258, Backspace: 259, Insert: 260, Delete: 261,
    ArrowRight: 262, ArrowLeft: 263, ArrowDown: 264, ArrowUp: 265, PageUp: 266, PageDown: 267,
    Home: 268, End: 269, Pause: 284, Space: 32, Quote: 39, Comma: 44, Minus: 45, Period: 46, Slash: 47,
    Semicolon: 59, Equal: 61, BracketLeft: 91, Backslash: 92, BracketRight: 93, Backquote: 96,
    NumpadSubtract: 333, NumpadAdd: 334, NumpadMultiply: 332, NumpadDivide: 331,
    ShiftLeft: 340, ControlLeft: 341, AltLeft: 342, ShiftRight: 344, ControlRight: 345, AltRight: 346,
  };
  for (let i = 0; i < 26; i++) KEYS["Key" + String.fromCharCode(65 + i)] = 65 + i;
  for (let i = 0; i < 10; i++) { KEYS["Digit" + i] = 48 + i; KEYS["Numpad" + i] = 320 + i; }
  for (let i = 1; i <= 12; i++) KEYS["F" + i] = 289 + i;

  function cleanText(s) {
    return s.replace(/\x1b\[[0-9;?]*[A-Za-z]/g, "").replace(/\r/g, "");
  }

  // What the program printed: the console after DOSBox-X echoes the program
  // line, up to the line [autoexec] prints after it.  (The shell's prompt
  // would not do: the console hook hands over whole lines only.)
  const ENDED = "(RAYCASTR has ended: Start on the page runs it again.)";
  function reportOf(text) {
    const at = text.lastIndexOf(">" + api.command + "\n");
    if (!api.command || at < 0) return { lines: [], ended: false };
    const body = text.slice(at + api.command.length + 2);
    const end = body.indexOf(ENDED + "\n");
    const own = end >= 0 ? body.slice(0, end) : body;
    return { lines: own === "" ? [] : own.replace(/\n$/, "").split("\n"), ended: end >= 0 };
  }

  function base64(bytes) {
    let s = "";
    for (let i = 0; i < bytes.length; i += 0x8000)
      s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
    return btoa(s);
  }

  // The program line for [autoexec]: RAYCASTR.EXE DATA\SCENE [switches].
  const SWITCH_CHARS = /[A-Za-z0-9/:.,+\-? \\]/g;
  function programLine(manifest, params) {
    const scene = params.get("scene") || manifest.scenes[0];
    if (!manifest.scenes.includes(scene)) throw new Error(`no scene ${scene} in DATA\\`);
    const args = (params.get("args") || "").trim().replace(/\s+/g, " ");
    // The line goes into a DOS batch: no redirection, pipes or variables.
    const bad = args.replace(SWITCH_CHARS, "");
    if (bad) throw new Error(`switches may not contain ${bad}`);
    return `${manifest.exe} DATA\\${scene}${args ? " " + args : ""}`;
  }

  // dosbox.conf with its program line (the [autoexec] line that runs the
  // EXE) replaced, and a line after it that tells the end (not echoed: @).
  // Ahead of it, DOSBox-X's boot without its one-second BIOS logo; every
  // setting the program runs with stays as the project measures with.
  // (startbanner=false would drop the shell's banner too, but this build
  // then aborts at start: "unreachable".)
  const BOOT = "[dosbox]\nfastbioslogo=true\n\n";
  function confWith(conf, line, exe) {
    const re = new RegExp(`^[ \\t]*${exe.replace(".", "\\.")}\\b.*$`, "im");
    const autoexec = conf.search(/^\[autoexec\]/im);
    if (autoexec < 0 || !re.test(conf.slice(autoexec))) throw new Error(`DOSBOX.CONF has no ${exe} line in [autoexec]`);
    return BOOT + conf.slice(0, autoexec) + conf.slice(autoexec).replace(re, `${line}\n@echo ${ENDED}`);
  }

  // A scene's title and effects as the program reads them (src/base/scene.cpp):
  // keywords in any case before the map, the last of each counts, effects
  // default to textures floorceil face.
  function sceneInfo(file, text) {
    let title = "", effects = "textures floorceil face";
    for (const line of text.split(/\r?\n/)) {
      const m = /^\s*(\S+)\s*(.*?)\s*$/.exec(line);
      if (!m || m[1].startsWith("#")) continue;
      const kw = m[1].toLowerCase();
      if (kw === "map") break;
      if (kw === "scene") title = m[2];
      if (kw === "effects") effects = m[2].toLowerCase().split(/\s+/).join(" ");
    }
    return { file, title, effects };
  }

  async function fillChooser(manifest, params) {
    const texts = await Promise.all(manifest.scenes.map((s) => fetched("dos/DATA/" + s).then((r) => r.text())));
    api.scenes = manifest.scenes.map((s, i) => sceneInfo(s, texts[i]));
    const select = $("scene");
    for (const s of api.scenes) {
      const o = document.createElement("option");
      o.value = s.file;
      o.textContent = `${s.file}: ${s.title || "(no title)"} \u2014 ${s.effects || "no effects"}`;
      select.appendChild(o);
    }
    select.value = params.get("scene") || manifest.scenes[0];
  }

  const $ = (id) => document.getElementById(id);
  let canvas, ctx, status, reportBox, rate, overlay, image = null, pixels = null;

  function say(text) {
    status.textContent = text;
  }

  function fail(message) {
    api.state = "error";
    api.error = message;
    overlay.textContent = "";
    say("Error: " + message);
  }

  // The overlay on the canvas says what is being waited for until the
  // program's first picture replaces it.  Four times a second, and the page
  // is touched only when the text changes: a repaint on every animation
  // frame would take CPU from the emulator's start.
  function showProgress() {
    if (api.state !== "loading") return;
    let text = progress.step;
    if (progress.step === "Fetching the emulator" && progress.wasmTotal)
      text += ` (${(progress.wasmBytes / 1e6).toFixed(1)} of ${(progress.wasmTotal / 1e6).toFixed(1)} MB)`;
    show(overlay, text + "\u2026");
  }
  function show(element, text) {
    if (element.textContent !== text) element.textContent = text;
  }

  // Frames: each update the emulator sends is painted at once (a frame is
  // never replaced by the next one unseen), but only the program's own:
  // mode 13h after its line ran, not DOSBox-X's boot screens.
  function onFrame(rgb, rgba) {
    api.frames++;
    if (api.state !== "running" || !image) return;
    const src = rgb || rgba, step = rgb ? 3 : 4;
    for (let s = 0, o = 0; o < pixels.length; s += step, o++)
      pixels[o] = 0xff000000 | (src[s + 2] << 16) | (src[s + 1] << 8) | src[s];   // RGBA, little-endian
    ctx.putImageData(image, 0, 0);
    api.painted.push(performance.now());
    if (api.painted.length === 1) {
      mark("first-picture");
      overlay.textContent = "";
      canvas.focus();
    }
  }

  // The live rate: program frames painted in the last second.
  function showRate() {
    const now = performance.now();
    let n = 0;
    for (let i = api.painted.length - 1; i >= 0 && api.painted[i] > now - 1000; i--) n++;
    show(rate, api.state === "running" ? `${n} f/s on the canvas` : "");
  }

  function onFrameSize(w, h) {
    api.frameSizes.push([w, h]);
    canvas.width = w;
    canvas.height = h;
    canvas.style.width = Math.round((w * 400) / h) + "px";  // 400 lines high, square pixels
    image = ctx.createImageData(w, h);
    pixels = new Uint32Array(image.data.buffer);
    // Mode 13h (640x400 here) once the program has started: DOSBox-X also
    // opens at 640x400 before its BIOS screen.
    if (api.state === "loading" && w === 640 && h === 400 && programStarted()) {
      api.state = "running";
      say(`Running ${api.command}: click the screen if the keys do nothing.`);
    }
  }

  const programStarted = () => cleanText(raw).includes(">" + api.command + "\n");

  // The program's output is shown once: in the report box, which takes the
  // canvas's place when the program has ended (the DOS screen behind would
  // show the same lines again).
  function onStdout(text) {
    raw += text;
    if (api.state === "loading" && progress.step !== "RAYCASTR is loading its scene" && programStarted()) {
      mark("program-started");
      progress.step = "RAYCASTR is loading its scene";
    }
    const r = reportOf(cleanText(raw));
    show(reportBox, r.lines.join("\n"));
    if (r.ended && (api.state === "loading" || api.state === "running")) {
      mark("ended");
      api.state = "quit";
      $("stage").hidden = true;
      overlay.textContent = "";
      say(`${api.command} has ended; its output is below. Start runs it again.`);
    }
  }

  // Keys typed into the canvas go to the emulated keyboard; all held keys
  // are let go when the canvas loses focus, so none sticks down.
  const held = new Set();
  function key(e, down) {
    const code = KEYS[e.code];
    if (code === undefined || !api.ci) return;
    e.preventDefault();
    if (down && (e.repeat || held.has(code))) return;
    if (down) held.add(code); else held.delete(code);
    api.ci.sendKeyEvent(code, down);
  }
  function listen() {
    canvas.addEventListener("keydown", (e) => key(e, true));
    canvas.addEventListener("keyup", (e) => key(e, false));
    canvas.addEventListener("blur", () => {
      for (const code of held) api.ci.sendKeyEvent(code, false);
      held.clear();
    });
    canvas.addEventListener("mousedown", () => canvas.focus());
  }

  // The emulator starts as soon as its parts are in; the chooser fills in
  // alongside.
  async function start() {
    const params = new URLSearchParams(location.search);
    $("args").value = params.get("args") || "";
    const manifest = await manifestP;
    fillChooser(manifest, params).catch((e) => fail(e.message));
    api.command = programLine(manifest, params);
    const conf = confWith(await confP, api.command, manifest.exe);
    const [drive, workerUrl] = await Promise.all([driveP, workerP]);
    await wasmP;
    progress.step = "Starting DOSBox-X";
    emulators.pathPrefix = "";
    emulators.wdosboxxJs = workerUrl;
    const ci = await emulators.dosboxXWorker([drive, { dosboxConf: conf, jsdosConf: { version: "8.4.2" } }]);
    mark("emulator-started");
    if (progress.step === "Starting DOSBox-X") progress.step = "DOS is starting " + manifest.exe;
    api.ci = ci;
    ci.events().onFrameSize(onFrameSize);
    ci.events().onFrame(onFrame);
    ci.events().onStdout(onStdout);
    if (ci.width() && ci.height()) onFrameSize(ci.width(), ci.height());
  }

  document.addEventListener("DOMContentLoaded", () => {
    canvas = $("screen"); status = $("status"); reportBox = $("report"); rate = $("rate"); overlay = $("progress");
    ctx = canvas.getContext("2d");
    listen();
    showProgress();
    setInterval(() => { showProgress(); showRate(); }, 250);
    start().catch((e) => fail(e.message));
  });
})();

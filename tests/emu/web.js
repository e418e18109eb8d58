// web.js -- the web page (build/web/, cmake target `web`) in Debian's
// headless Chromium, driven by puppeteer-core: the page boots RAYCASTR.EXE
// in DOSBox-X with dosbox.conf's settings and plays it like a person would.
//   - every request goes to the local server (nothing from the network);
//   - the first picture (the page's performance mark raycastr:first-picture,
//     from navigation) within FIRST_PICTURE_MS of page time (the best of up
//     to three first starts, nothing cached in each): the mark less
//     the time the host's other processes kept the browser's threads
//     waiting in the run queue (Linux schedstat; see pageTime), with the
//     wall-clock mark printed beside it; a progress line while loading;
//   - the help line links to a README the server has; the scene chooser
//     offers every data/*.SCN with the title and effects read from it, and
//     no two scenes share a title;
//   - mode 13h comes up and the keyboard focus is on the canvas;
//   - the first frame, as the emulator itself hands it to the page (not a
//     browser screenshot), equals tests/golden/demo_start.pcx doubled in the
//     DAC's colours (tools/harness/lib/screen.js), the face box aside, and
//     the canvas shows that frame;
//   - UP held in the canvas changes the view;
//   - RIGHT held from the first picture to ESC: the canvas gets 90 % of the
//     report's Frames at least (see checkTurning), the live f/s readout
//     shows the rate, and the ESC report has its lines and a Position;
//   - the report appears once: in the screen's place, the screen hidden;
//   - /? shows the program's list (src/game/options.cpp's HELP_TEXT);
//   - the scene chooser starts FIG1.SCN, whose first frame is fig1_start;
//   - switches that would redirect in DOS are refused.
// It starts and stops the server and the browser itself, saves the page as
// OUT_DIR/page.png (docs/web/page.png is a copy) and, on a mismatch, a diff
// page under OUT_DIR.  Exits 77 (skipped) only when Chromium cannot start.
//   node web.js WEB_DIR OUT_DIR
"use strict";
const fs = require("fs");
const os = require("os");
const path = require("path");
const { test } = require("node:test");
const assert = require("node:assert/strict");
const { checkReport, parseReport, TICKS_PER_SECOND } = require("./common");
const { decodePcx } = require("../../tools/harness/lib/image");
const { screenOf, inBox } = require("../../tools/harness/lib/screen");
const { diffImage, writeDiffPage } = require("../../tools/harness/lib/diffpage");
const serve = require("../../tools/web/serve");

const ROOT = path.join(__dirname, "../..");
const HARNESS = path.join(ROOT, "tools/harness");
const [webDir, outDir = path.join(ROOT, "build/web-test")] = process.argv.slice(2);
if (!webDir || !fs.existsSync(path.join(webDir, "index.html"))) {
  console.error("usage: node web.js WEB_DIR OUT_DIR (WEB_DIR: build/web, cmake --build build --target web)");
  process.exit(2);
}

const FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
  "--disable-background-networking", "--disable-component-update", "--disable-sync"];
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// FACE_X/Y/W/H from the program's config.h, wherever under src/ it is.
function faceBox() {
  const find = (dir) => {
    for (const e of fs.readdirSync(dir, { withFileTypes: true })) {
      const p = path.join(dir, e.name);
      if (e.isDirectory()) { const f = find(p); if (f) return f; }
      else if (e.name === "config.h" && /\bFACE_X = \d+/.test(fs.readFileSync(p, "utf8"))) return p;
    }
    return null;
  };
  const file = find(path.join(ROOT, "src"));
  if (!file) throw new Error("no config.h with FACE_X under src/");
  const src = fs.readFileSync(file, "utf8");
  const get = (n) => Number(new RegExp(`\\b${n} = (\\d+)`).exec(src)[1]);
  return { x: get("FACE_X"), y: get("FACE_Y"), w: get("FACE_W"), h: get("FACE_H") };
}

// povs.txt: name scene x y degrees.
function pov(name) {
  const line = fs.readFileSync(path.join(ROOT, "tests/golden/povs.txt"), "utf8").split("\n")
    .map((l) => l.trim().split(/\s+/)).find((f) => f[0] === name);
  if (!line) throw new Error(`no ${name} in povs.txt`);
  return { scene: line[1], x: +line[2], y: +line[3], deg: +line[4] };
}

function chromiumPath() {
  if (process.env.CHROMIUM) return process.env.CHROMIUM;
  return ["/usr/bin/chromium", "/usr/bin/chromium-browser"].find((p) => fs.existsSync(p)) ?? null;
}

async function launch() {
  const exe = chromiumPath();
  if (!exe) skip("no chromium binary (apt-get install chromium, or set CHROMIUM)");
  const puppeteer = require(require.resolve("puppeteer-core", { paths: [HARNESS] }));
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), "raycastr-web-"));
  try {
    const browser = await puppeteer.launch({
      executablePath: exe, headless: false, args: [...FLAGS, `--user-data-dir=${profile}`], timeout: 30000,
    });
    return { browser, profile };
  } catch (e) {
    fs.rmSync(profile, { recursive: true, force: true });
    skip(`chromium (${exe}) cannot start: ${e.message.split("\n")[0]}`);
  }
}

function skip(why) {
  console.log(`SKIP web: ${why}`);
  process.exit(77);
}

// The emulator's screen as the page has it: {width, height, data: RGBA}.
async function emulatorScreen(page) {
  const s = await page.evaluate(() => window.raycastr.screenshot());
  return { width: s.width, height: s.height, data: new Uint8Array(Buffer.from(s.data, "base64")) };
}

// Screenshots every 300 ms until two in a row agree outside the face box
// (the program has drawn its first frame and waits for keys); that one.
async function settledScreen(page, ignored, ms = 20000) {
  const until = Date.now() + ms;
  let last = await emulatorScreen(page);
  for (;;) {
    await sleep(300);
    const now = await emulatorScreen(page);
    const same = now.width === last.width && now.height === last.height && diffImage(last, now, undefined, ignored).pixels === 0;
    const drawn = new Set(Array.from({ length: 64 }, (_, i) => now.data[(i * 4111 * 4) % now.data.length])).size > 1;
    if (same && drawn) return now;
    if (Date.now() > until) return now;
    last = now;
  }
}

function compareGolden(check, name, got, ignored) {
  const want = screenOf(decodePcx(fs.readFileSync(path.join(ROOT, `tests/golden/${name}.pcx`))));
  const sized = got.width === want.width && got.height === want.height;
  check(sized, `${name}: emulator screen ${got.width}x${got.height} = ${want.width}x${want.height}`);
  if (!sized) return;
  const { pixels } = diffImage(want, got, undefined, ignored);
  const where = pixels ? `; see ${writeDiffPage(outDir, `web_${name}`, want, got, { ignored }).page}` : "";
  check(pixels === 0, `${name}: the page's first frame equals ${name}.pcx doubled, face box aside: ${pixels} pixels differ${where}`);
}

// The first picture's budget in page time (ms), from navigation.
const FIRST_PICTURE_MS = 5000;

// Run-queue waits of the browser's threads: every SAMPLE_MS, for each thread
// of each process started with the test's profile, /proc's schedstat (time
// on a CPU, time runnable but waiting for one).  The machine is shared: the
// wait is the time other processes took from the page.
const SAMPLE_MS = 50;
function threadsOf(profile) {
  const out = [];
  for (const pid of fs.readdirSync("/proc").filter((d) => /^\d+$/.test(d))) {
    try {
      if (!fs.readFileSync(`/proc/${pid}/cmdline`, "utf8").includes(profile)) continue;
      for (const tid of fs.readdirSync(`/proc/${pid}/task`)) {
        const comm = fs.readFileSync(`/proc/${pid}/task/${tid}/comm`, "utf8").trim();
        const [run, wait] = fs.readFileSync(`/proc/${pid}/task/${tid}/schedstat`, "utf8").split(" ").map((n) => Number(n) / 1e6);
        out.push({ pid, tid, comm, run, wait });
      }
    } catch { /* the process or thread has gone */ }
  }
  return out;
}
function sampler(profile) {
  const samples = [];
  const take = () => {
    const from = Date.now(), threads = threadsOf(profile);
    samples.push({ at: (from + Date.now()) / 2, threads });   // reading /proc takes a while on a busy machine
  };
  take();
  const timer = setInterval(take, SAMPLE_MS);
  return { samples, stop: () => { clearInterval(timer); take(); } };
}

// Page time to the first picture: its mark less the time the host's other
// processes took from the browser.  Per SAMPLE_MS interval (longer when the
// machine is busy: the sampler waits for a CPU too) the page's time is the
// interval less the run-queue waits of the browser's threads in it, but
// never less than the longest CPU time any one thread had in it (the page's
// work cannot be quicker than its busiest thread): on an idle machine that
// is the wall-clock interval, on a busy one the work the page did.  A starved emulator never sleeps, so its share could
// come out below the emulated time it takes on an idle machine: the
// program's own start-up (the report's Start-up line, emulated seconds) is
// the floor of the time from raycastr:program-started.
function pageTime(samples, origin, marks, startup) {
  if (!samples.at(-1).threads.some((t) => t.comm === "DedicatedWorker")) return { error: "no DedicatedWorker thread in the browser" };
  const deltas = (a, b, key) => b.threads.map((t) => t[key] - (a.threads.find((x) => x.tid === t.tid)?.[key] ?? 0));
  const most = (a, b, key) => Math.max(0, ...deltas(a, b, key));
  const all = (a, b, key) => deltas(a, b, key).reduce((x, y) => x + y, 0);
  // Page time at `ms` from navigation.
  const at = (ms) => {
    let page = 0;
    for (let i = 1; i < samples.length && samples[i].at <= origin + ms; i++) {
      if (samples[i].at <= origin) continue;
      const [a, b] = [samples[i - 1], samples[i]];
      const span = b.at - Math.max(a.at, origin);
      page += Math.min(span, Math.max(most(a, b, "run"), span - all(a, b, "wait")));
    }
    return page;
  };
  const started = at(marks["program-started"]);
  const booted = started - at(marks["emulator-started"]);
  const page = started + Math.max(at(marks["first-picture"]) - started, startup * 1000);
  return { wall: marks["first-picture"], compiled: at(marks["wasm-compiled"]), started, booted, page };
}

// A scene's title and effects read from its file (last scene/effects line
// before the map; effects default to textures floorceil face).
function sceneOf(file) {
  let title = "", effects = "textures floorceil face";
  for (const line of fs.readFileSync(path.join(ROOT, "data", file), "utf8").split(/\r?\n/)) {
    const [kw, ...rest] = line.trim().split(/\s+/);
    if (!kw || kw.startsWith("#")) continue;
    if (/^map$/i.test(kw)) break;
    if (/^scene$/i.test(kw)) title = rest.join(" ");
    if (/^effects$/i.test(kw)) effects = rest.join(" ").toLowerCase();
  }
  return { file, title, effects };
}

// The program's /? list: HELP_TEXT's string literals in options.cpp, with
// RAYCASTR_VERSION from options.h.
function helpText() {
  const src = fs.readFileSync(path.join(ROOT, "src/game/options.cpp"), "utf8");
  const version = /#define RAYCASTR_VERSION "([^"]*)"/.exec(fs.readFileSync(path.join(ROOT, "src/game/options.h"), "utf8"))[1];
  // The literals and macros after `HELP_TEXT[] =`, up to the first other token.
  const token = /\s*(?:"((?:[^"\\]|\\.)*)"|(RAYCASTR_VERSION))/y;
  token.lastIndex = src.indexOf("HELP_TEXT[] =") + "HELP_TEXT[] =".length;
  let text = "";
  for (let m; (m = token.exec(src));) text += m[2] ? version : m[1];
  text = text.replace(/\\n/g, "\n").replace(/\\\\/g, "\\").replace(/\\"/g, '"');
  return text.replace(/\n$/, "").split("\n");
}

const waitFor = (page, what, fn, ms, ...args) => page.waitForFunction(fn, { timeout: ms, polling: 50 }, ...args)
  .catch((e) => { throw new Error(`waiting for ${what}: ${e.message}`); });

// Boots the page at url (the browser's processes sampled while it loads).
async function open(browser, url, requests) {
  const page = await browser.newPage();
  page.on("request", (r) => requests.push(r.url()));
  page.on("pageerror", (e) => console.log(`page error: ${e.message}`));
  await page.goto(url, { waitUntil: "load", timeout: 30000 });
  return page;
}

// The first picture: waits for the mark (or the end, or an error) and
// reports the page's times.
async function firstPicture(page, sampling) {
  await waitFor(page, "the page's raycastr:first-picture mark", () => window.raycastr.marks()["first-picture"] !== null ||
    ["quit", "error"].includes(window.raycastr.state), 120000);
  sampling?.stop();
  return page.evaluate(() => ({ marks: window.raycastr.marks(), origin: performance.timeOrigin, state: window.raycastr.state, error: window.raycastr.error }));
}

const fmt = (ms) => (ms / 1000).toFixed(2) + " s";

// One first start's page time, printed with its marks.
function timed(samples, fp, startup) {
  if (fp.marks["first-picture"] === null) return { error: `no first picture (state ${fp.state}${fp.error ? ": " + fp.error : ""})`, wall: NaN };
  const t = pageTime(samples, fp.origin, fp.marks, startup);
  const steps = Object.entries(fp.marks).filter(([k, v]) => v !== null && k !== "ended").map(([k, v]) => `${k} ${fmt(v)}`).join(", ");
  console.log(`first picture: wall ${fmt(fp.marks["first-picture"])} from navigation (${steps}); page time ${t.error ?? fmt(t.page)} ` +
    `(wasm compiled at ${fmt(t.compiled)}, program started at ${fmt(t.started)} of which DOS's boot ${fmt(t.booted)}, start-up ${startup} s emulated); ` +
    `load average ${os.loadavg().map((l) => l.toFixed(1)).join(" ")}`);
  return { ...t, wall: fp.marks["first-picture"] };
}

test("web", async () => {
  const check = (ok, msg) => assert.ok(ok, msg);
  fs.mkdirSync(outDir, { recursive: true });
  const ignored = inBox(640, 2, faceBox());
  const start = pov("demo_start");
  const { browser, profile } = await launch();
  const server = await serve.start(webDir);
  const requests = [];
  try {
    // Loading: the progress line, then the first picture in page time.
    const sampling = sampler(profile);
    const page = await open(browser, server.url, requests);
    const progress = await page.$eval("#progress", (e) => e.textContent);
    const fp = await firstPicture(page, sampling);
    check(fp.state === "running", `page reaches mode 13h and paints (state ${fp.state}${fp.error ? ": " + fp.error : ""})`);
    if (fp.state !== "running") return;
    check(/\S/.test(progress) && progress !== await page.$eval("#progress", (e) => e.textContent),
      `a progress line while loading ("${progress}"), gone with the first picture`);
    const sizes = await page.evaluate(() => window.raycastr.frameSizes.map((s) => s.join("x")));
    check(sizes.at(-1) === "640x400", `video sizes ${sizes.join(" ")} end in 640x400`);

    // The help line, its README link and the scene chooser.
    const help = await page.$eval("#help", (e) => e.textContent);
    check(/Esc/.test(help) && /\/C\b/.test(help) && /\/P:/.test(help) && /\/\?/.test(help), "help line names the keys and switches, /? too");
    const readme = await page.evaluate(async () => {
      const a = [...document.querySelectorAll("#help a")].find((x) => /README/i.test(x.textContent));
      if (!a) return null;
      const r = await fetch(a.href);
      return { status: r.status, text: await r.text() };
    });
    check(readme?.status === 200 && /RAYCASTR/.test(readme.text), `README link serves the README (${readme?.status})`);
    await waitFor(page, "the chooser's options", () => document.querySelectorAll("#scene option").length > 0, 30000);
    const options = await page.$$eval("#scene option", (os) => os.map((o) => ({ file: o.value, text: o.textContent })));
    const shipped = fs.readdirSync(path.join(ROOT, "data")).filter((n) => /\.scn$/i.test(n)).sort().map(sceneOf);
    check(JSON.stringify(options.map((o) => o.file).sort()) === JSON.stringify(shipped.map((s) => s.file)),
      `scene chooser ${options.map((o) => o.file).join(",")} = data/*.SCN`);
    for (const s of shipped) {
      const o = options.find((x) => x.file === s.file);
      check(o && o.text.includes(s.title) && o.text.includes(s.effects), `chooser: ${s.file} with its title "${s.title}" and effects "${s.effects}" (${o?.text})`);
    }
    const titles = shipped.map((s) => s.title);
    check(new Set(titles).size === titles.length && titles.every((x) => x), `every scene has its own title: ${titles.join(" | ")}`);
    const conf = await page.evaluate(() => fetch("dos/DOSBOX.CONF").then((r) => r.text()));
    check(conf === fs.readFileSync(path.join(ROOT, "dosbox.conf"), "utf8"), "the page's DOSBOX.CONF is dosbox.conf");

    const focused = await page.evaluate(() => document.activeElement?.id);
    check(focused === "screen", `keyboard focus on the canvas (${focused})`);

    // The first frame: the emulator's screen, then what the canvas shows.
    const first = await settledScreen(page, ignored);
    compareGolden(check, "demo_start", first, ignored);
    const canvas = await canvasImage(page);
    const canvasDiff = canvas.width === first.width && canvas.height === first.height
      ? diffImage(first, canvas, undefined, ignored).pixels : "all";
    check(canvasDiff === 0, `the canvas shows the emulator's frame, face box aside: ${canvasDiff} pixels differ`);

    // UP held in the canvas until the view has moved by a sixth of a cell's
    // frames: the view moves.
    await hold(page, "ArrowUp", 15);
    const walked = await emulatorScreen(page);
    const moved = walked.width === first.width && walked.height === first.height
      ? diffImage(first, walked, undefined, ignored).pixels : 0;
    check(moved > 640 * 400 / 20, `holding UP changes the view: ${moved} pixels of ${walked.width}x${walked.height} differ (> 5 %)`);

    // ESC: the report, once, in the screen's place (the screen shows the DOS
    // prompt and the same lines: it is hidden).
    const report = await quit(page, "page-report.png");
    checkReport(report);
    const pos = /^Position: (\d+) (\d+) (\d+\.\d\d)$/.exec(report.find((l) => l.startsWith("Position:")) ?? "");
    check(pos !== null, `report has a Position line`);
    if (pos) {
      const [x, y, deg] = [+pos[1], +pos[2], +pos[3]];
      const rad = (start.deg * Math.PI) / 180;
      const ahead = (x - start.x) * Math.cos(rad) + (y - start.y) * Math.sin(rad);
      check(ahead > 0 && deg === start.deg, `Position ${x} ${y} ${deg} is ahead of ${start.x} ${start.y} facing ${start.deg} (by ${ahead.toFixed(1)})`);
    }
    const shown = await page.evaluate(() => ({
      stage: getComputedStyle(document.getElementById("stage")).display,
      count: document.body.innerText.split("Raycasting Performance").length - 1,
    }));
    check(shown.stage === "none" && shown.count === 1, `the report appears once (${shown.count} times; the screen's display ${shown.stage})`);

    // The first picture's time, with the program's start-up from its report.
    const startup = /^Start-up: (\d+\.\d\d) s$/.exec(report.find((l) => l.startsWith("Start-up:")) ?? "");
    check(startup !== null, "report has a Start-up line");
    const seconds = startup ? +startup[1] : 0;
    const times = [timed(sampling.samples, fp, seconds)];
    await page.close();
    // The other processes can only add to it: when over, up to two more
    // first starts, each in a context of its own (nothing cached), and the
    // best counts.
    while (times.length < 3 && Math.min(...times.map((x) => x.page ?? Infinity)) > FIRST_PICTURE_MS) {
      const context = await browser.createBrowserContext();
      const again = sampler(profile);
      const p = await context.newPage();
      await p.goto(server.url, { waitUntil: "load", timeout: 30000 });
      times.push(timed(again.samples, await firstPicture(p, again), seconds));
      await context.close();
    }
    const best = Math.min(...times.map((x) => x.page ?? Infinity));
    check(best <= FIRST_PICTURE_MS, `first picture within ${fmt(FIRST_PICTURE_MS)} of page time in the best of ${times.length} starts: ` +
      times.map((x) => `${x.error ?? fmt(x.page)} (wall ${fmt(x.wall)})`).join(", "));

    // RIGHT held from the first picture to ESC, on a fresh start.
    const page2 = await open(browser, server.url, requests);
    const fp2 = await firstPicture(page2);
    check(fp2.state === "running", `second start paints (state ${fp2.state}${fp2.error ? ": " + fp2.error : ""})`);
    if (fp2.state !== "running") return;
    console.log(`first picture again (files cached): wall ${fmt(fp2.marks["first-picture"])}`);
    await page2.keyboard.down("ArrowRight");
    await waitFor(page2, "90 program frames on the canvas while turning", () => window.raycastr.painted.length >= 90, 120000);
    const readout = await page2.$eval("#rate", (e) => e.textContent);
    await page2.screenshot({ path: path.join(outDir, "page.png"), fullPage: true });
    // Painted up to ESC (after it the text screen is painted too); the
    // frames the program draws before it sees ESC are in Frames only.
    const painted = await page2.evaluate(() => window.raycastr.painted);
    const turned = await quit(page2, "page-turned.png", "ArrowRight");
    checkReport(turned);
    checkTurning(check, turned, painted, readout);
    await page2.close();

    // /?: the program's list on the page.
    const page3 = await open(browser, `${server.url}?scene=DEMO.SCN&args=${encodeURIComponent("/?")}`, requests);
    await waitFor(page3, "the end of RAYCASTR /?", () => ["quit", "error"].includes(window.raycastr.state), 120000);
    const q = await page3.evaluate(() => ({ state: window.raycastr.state, error: window.raycastr.error,
      text: document.getElementById("report").textContent, stage: getComputedStyle(document.getElementById("stage")).display }));
    const want = helpText();
    const got = q.text.split("\n");
    check(q.state === "quit" && JSON.stringify(got) === JSON.stringify(want) && q.stage === "none",
      `/? shows the program's list in the screen's place (${q.state}${q.error ? ": " + q.error : ""}): ${JSON.stringify(got.slice(0, 2))}... ` +
      `${got.length} lines, ${want.length} in HELP_TEXT`);
    await page3.close();

    // The chooser: FIG1.SCN through the form, as a person picks it.
    const page4 = await open(browser, server.url, requests);
    await waitFor(page4, "the chooser's options", () => document.querySelectorAll("#scene option").length > 0, 30000);
    const fig = pov("fig1_start");
    await page4.select("#scene", fig.scene);
    await Promise.all([page4.waitForNavigation({ timeout: 30000 }), page4.click("#choose button")]);
    const fp4 = await firstPicture(page4);
    const command = await page4.evaluate(() => window.raycastr.command);
    check(fp4.state === "running" && command.includes(`DATA\\${fig.scene}`), `chooser runs ${command} (state ${fp4.state})`);
    if (fp4.state === "running") compareGolden(check, "fig1_start", await settledScreen(page4, ignored), ignored);
    await page4.close();

    // Switches go into a DOS command line: a redirection is refused, not run.
    const page5 = await open(browser, `${server.url}?scene=DEMO.SCN&args=${encodeURIComponent("/C >NUL")}`, requests);
    await waitFor(page5, "the page's refusal", () => window.raycastr.state !== "loading", 30000).catch(() => {});
    const r5 = await page5.evaluate(() => ({ state: window.raycastr.state, error: window.raycastr.error }));
    check(r5.state === "error" && /may not contain >/.test(r5.error), `switches "/C >NUL" refused (${r5.state}: ${r5.error})`);
    await page5.close();

    const foreign = requests.filter((u) => !u.startsWith(server.url) && !/^(data|blob):/.test(u));
    check(requests.length > 0 && foreign.length === 0, `all ${requests.length} requests go to ${server.url}${foreign.length ? ": not " + foreign.join(" ") : ""}`);
  } finally {
    await browser.close().catch(() => {});
    server.closeAllConnections();
    server.close();
    fs.rmSync(profile, { recursive: true, force: true });
  }
});

// The canvas while turning.  The program turns every frame by the time the
// frame took (src/game/move.cpp), so with RIGHT held each frame it draws
// differs from the one before, and DOSBox-X hands the page each refresh
// whose lines changed.  The report's Frames are the frames after the first
// picture, up to ESC; the canvas's over the same emulated time are those
// painted after the first, and they must be 90 % of Frames at least: the
// canvas's rate at least 0.9 x the report's f/s.  The rates are per
// emulated second (Ticks / 18.2065): the emulator falls behind the wall
// clock when the machine is busy, the program's f/s does not.
function checkTurning(check, report, painted, readout) {
  const r = parseReport(report);
  if (!r) return;
  const seconds = r.ticks / TICKS_PER_SECOND;
  const after = painted.length - 1; // the first picture is drawn before the frames the report counts
  const wall = (painted.at(-1) - painted[0]) / 1000;
  console.log(`turning: ${after} frames painted after the first picture in ${wall.toFixed(2)} s wall ` +
    `(${(after / wall).toFixed(2)} f/s), ${(after / seconds).toFixed(2)} per emulated second; ` +
    `the report: ${r.frames} frames (${r.fps} f/s), ${r.ticks} ticks; readout "${readout}"`);
  check(after >= 0.9 * r.frames, `the canvas got ${after} frames of the report's ${r.frames} ` +
    `(${(after / seconds).toFixed(2)} of ${r.fps} f/s, >= 90 %)`);
  const shown = /^(\d+) f\/s on the canvas$/.exec(readout);
  check(shown && +shown[1] > 0, `the live readout shows frames per second on the canvas ("${readout}")`);
}

// ESC (with `held` let go after it): waits for the end, saves the page as
// OUT_DIR/png; the report's lines from the page.
async function quit(page, png, held) {
  await page.keyboard.down("Escape");
  if (held) await page.keyboard.up(held);
  await waitFor(page, "the program's end after ESC", () => window.raycastr.state !== "running", 60000);
  await page.keyboard.up("Escape");
  const state = await page.evaluate(() => window.raycastr.state);
  assert.ok(state === "quit", `ESC ends the program (state ${state})`);
  const text = (await page.$eval("#report", (e) => e.textContent)).split("\n");
  const report = text.slice(Math.max(0, text.indexOf("Raycasting Performance")));   // after the title line
  await page.screenshot({ path: path.join(outDir, png), fullPage: true });
  console.log(report.map((l) => `  | ${l}`).join("\n"));
  return report;
}

// UP or another key held until n more frames have reached the canvas.
async function hold(page, key, n) {
  const from = await page.evaluate(() => window.raycastr.painted.length);
  await page.keyboard.down(key);
  await waitFor(page, `${n} frames on the canvas with ${key} held`, (k) => window.raycastr.painted.length >= k, 60000, from + n)
    .finally(() => page.keyboard.up(key));
  await sleep(300);
}

async function canvasImage(page) {
  const shown = await page.evaluate(async () => {
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const c = document.getElementById("screen");
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height);
    let s = ""; const b = d.data;
    for (let i = 0; i < b.length; i += 0x8000) s += String.fromCharCode.apply(null, b.subarray(i, i + 0x8000));
    return { width: d.width, height: d.height, data: btoa(s) };
  });
  return { width: shown.width, height: shown.height, data: new Uint8Array(Buffer.from(shown.data, "base64")) };
}

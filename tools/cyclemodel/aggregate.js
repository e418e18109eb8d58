// aggregate.js -- turns a stream of trace lines into modelled clocks per
// machine, per stage, per routine and per instruction form, without keeping
// the trace (a /C frame is about 270,000 instructions).
//
// Routines come from the link map (offsets in the code segment, and in the
// variants' segment that follows it: asm/dda.asm, asm/fine.asm and
// asm/float.asm, called far); code executing in other segments above the
// program is the compiled scalers, which the program generates at run time
// into DOS-allocated segments.
// Stages are *dynamic extents*: from the entry of a stage's root routine
// until the stack pointer rises above its entry value (its return), so a
// helper such as __divdi3 or a scaler counts for the stage that called it.
// Hardware interrupts (a transfer after an instruction that does not
// transfer) count as "other" until their IRET, whatever they interrupt.
"use strict";
const fs = require("fs");
const { execFileSync } = require("child_process");
const { parseLine } = require("./trace_line");
const { MACHINES, cost, dosboxCycles, formKey } = require("./costs");

// Stage roots by symbol name (the C++ and the asm set both; a rename in src/
// or asm/ must be followed here -- report.js fails if a stage has no root).
const STAGE_ROOTS = {
  cast: /^(asm_gen_view|asm_view_(fine|dda|float)|gen_view(_fine|_dda|_float)?\()/,
  fill: /^(asm_fill_floor_ceiling|fill_floor_ceiling\()/,
  walls: /^(walls_(textured|textured_lit|flat|flat_lit)\(|\(anonymous namespace\)::(textured|textured_lit|flat|flat_lit)_asm\()/,
  present: /^present_frame\(/,
};
const FRAME_MARK = /^render_frame\(/;
const STAGES = ["cast", "fill", "walls", "present", "other"];

// [{addr, name}] sorted: the .text output section's input sections (named by
// their demangled function, or by object file for asm) and global symbols;
// its `variants` property the same for the .variants section, with `paras`,
// that segment's distance from CS (__variants_paras), or null without one.
function readMap(text) {
  const out = [], variants = [];
  let inText = false, inVariants = false, pending = null, paras = null;
  for (const line of text.split("\n")) {
    if (/^\.\S/.test(line)) { inText = /^\.text\s/.test(line); inVariants = /^\.variants\s/.test(line); }
    let m;
    if ((m = line.match(/^\s+0x([0-9a-f]+)\s+__variants_paras = /))) paras = parseInt(m[1], 16);
    if (inVariants) {
      if ((m = line.match(/^ \.variants\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S+)\s*$/)))
        add(variants, ".variants", parseInt(m[1], 16), parseInt(m[2], 16), m[3]);
      else if ((m = line.match(/^\s+0x([0-9a-f]+)\s{10,}([A-Za-z_].*\S)\s*$/)) && !/=/.test(m[2]))
        variants.push({ addr: parseInt(m[1], 16), name: m[2], sym: true });
      continue;
    }
    if (!inText) continue;
    if ((m = line.match(/^ (\.text\.\S+|\.text|\.startup)(?:\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S+))?\s*$/))) {
      pending = m[1];
      if (m[2]) { add(out, pending, parseInt(m[2], 16), parseInt(m[3], 16), m[4]); pending = null; }
    } else if (pending && (m = line.match(/^\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S+)\s*$/))) {
      add(out, pending, parseInt(m[1], 16), parseInt(m[2], 16), m[3]);
      pending = null;
    } else if ((m = line.match(/^\s+0x([0-9a-f]+)\s{10,}([A-Za-z_(].*\S)\s*$/)) && !/=/.test(m[2])) {
      out.push({ addr: parseInt(m[1], 16), name: m[2], sym: true });
    }
  }
  demangle(out);
  const byAddr = (a, b) => a.addr - b.addr || (a.sym ? 1 : 0) - (b.sym ? 1 : 0);
  out.sort(byAddr);
  out.variants = variants.sort(byAddr);
  out.variants.paras = variants.length ? paras : null;
  return out;
}
function add(out, section, addr, size, obj) {
  if (size === 0) return;
  const name = section.startsWith(".text.") ? section.slice(6) : require("path").basename(obj);
  out.push({ addr, name, mangled: section.startsWith(".text._Z") });
}
function demangle(out) {
  const todo = out.filter((e) => e.mangled);
  if (!todo.length) return;
  let names;
  try { names = execFileSync("c++filt", { input: todo.map((e) => e.name).join("\n") }).toString().split("\n"); }
  catch { return; }
  todo.forEach((e, i) => { e.name = names[i] || e.name; });
}

function routineAt(map, off) {
  let lo = 0, hi = map.length - 1, best = null;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    if (map[mid].addr <= off) { best = map[mid]; lo = mid + 1; } else hi = mid - 1;
  }
  return best ? best.name : "?";
}

function findRoots(map) {
  const roots = new Map();
  for (const e of map) for (const [stage, re] of Object.entries(STAGE_ROOTS)) if (re.test(e.name)) roots.set(e.addr, stage);
  const mark = map.find((e) => FRAME_MARK.test(e.name));
  return { roots, markAddr: mark ? mark.addr : null };
}

// An instruction that transfers control by itself (so a change of cs:ip
// after any other one is a hardware interrupt).
const TRANSFERS = /^(j|call|ret|loop|int|iret|callback|jcxz|jecxz)/;

class Aggregator {
  // opts: map (readMap), progCS, machines (names), stopAt(count of marks)
  constructor({ map, progCS }) {
    this.map = map;
    this.progCS = progCS;
    const { roots, markAddr } = findRoots(map);
    this.roots = roots;
    this.markAddr = markAddr;
    this.machines = Object.entries(MACHINES);
    this.state = Object.fromEntries(this.machines.map(([n]) => [n, { credit: 0 }]));
    this.stageStack = [];   // [{stage, esp}] dynamic extents
    this.irqStack = [];     // [esp at ISR entry]
    this.prev = null;
    this.marks = 0;
    this.routineCache = new Map();
    this.reset();
  }
  reset() {
    const z = () => Object.fromEntries(this.machines.map(([n]) => [n, 0]));
    this.instructions = 0;
    this.dosbox = 0;
    this.unknown = new Map();
    this.stages = Object.fromEntries(STAGES.map((s) => [s, { ...z(), instructions: 0, dosbox: 0 }]));
    this.routines = new Map();
    this.forms = new Map();
    this.total = z();
    this.frameList = [];   // per whole frame: {clocks: {machine}, present: {machine}, instructions}
    this.frame = { clocks: z(), present: z(), instructions: 0 };
  }
  // Closes the frame that ends at a render_frame mark (or at the window's
  // end): its clocks per machine, all of it and its present stage.
  closeFrame(index = this.marks - 1) {
    if (this.frame.instructions === 0) return;
    this.frame.index = index;
    this.frameList.push(this.frame);
    const z = () => Object.fromEntries(this.machines.map(([n]) => [n, 0]));
    this.frame = { clocks: z(), present: z(), instructions: 0 };
  }
  routineOf(ins) {
    if (ins.cs === this.progCS) return routineAt(this.map, ins.ip);
    const v = this.map.variants;
    if (v && v.paras !== null && ins.cs === this.progCS + v.paras) return routineAt(v, ins.ip);
    if (ins.cs > this.progCS && ins.cs < 0xa000) return `compiled scalers (seg ${ins.cs.toString(16).toUpperCase()})`;
    return ins.cs >= 0xc000 ? "BIOS (DOSBox callbacks)" : "DOS";
  }
  // Feed one parsed instruction; costs are charged to the previous one (its
  // cost needs the next: was the jump taken, how many rep iterations ran).
  feed(ins) {
    if (this.prev) this.charge(this.prev, ins);
    this.track(ins);
    this.prev = ins;
  }
  // Ends a sampled frame at `next` (the next frame's first instruction, not
  // traced further): the frames between are not seen, so nothing carries over.
  endFrame(next, index) {
    this.charge(this.prev, next);
    this.prev = null;
    this.closeFrame(index);
    this.stageStack = [];
    this.irqStack = [];
  }
  finish() {
    if (this.prev) this.charge(this.prev, null);
    this.prev = null;
    this.closeFrame();
  }
  // Update stage and interrupt extents for the instruction about to run.
  track(ins) {
    const p = this.prev;
    while (this.irqStack.length && ins.regs.esp > this.irqStack[this.irqStack.length - 1]) this.irqStack.pop();
    if (p && !TRANSFERS.test(p.dis.replace(/^(rep\w*|lock)\s+/, "")) &&
        !(ins.cs === p.cs && ins.ip === ((p.ip + p.len) & 0xffff)) && !(ins.cs === p.cs && ins.ip === p.ip)) {
      this.irqStack.push(ins.regs.esp);
    }
    if (!this.irqStack.length) {
      while (this.stageStack.length && ins.regs.esp > this.stageStack[this.stageStack.length - 1].esp) this.stageStack.pop();
      const root = ins.cs === this.progCS && this.roots.get(ins.ip);
      if (root && !(this.stageStack.length && this.stageStack[this.stageStack.length - 1].esp === ins.regs.esp))
        this.stageStack.push({ stage: root, esp: ins.regs.esp });
    }
    if (ins.cs === this.progCS && ins.ip === this.markAddr) {
      this.closeFrame();
      this.marks++;
    }
    ins.stage = this.irqStack.length ? "other" : (this.stageStack.length ? this.stageStack[this.stageStack.length - 1].stage : "other");
    let r = this.routineCache.get(ins.st);
    if (r === undefined) this.routineCache.set(ins.st, (r = this.routineOf(ins)));
    ins.routine = r;
  }
  charge(ins, next) {
    this.instructions++;
    this.frame.instructions++;
    const st = this.stages[ins.stage];
    st.instructions++;
    let r = this.routines.get(ins.routine);
    if (!r) this.routines.set(ins.routine, (r = { instructions: 0, stage: ins.stage, clocks: {} }));
    r.instructions++;
    let first = null;
    for (const [name, mach] of this.machines) {
      const c = cost(ins, next, mach, this.state[name]);
      first = first || c;
      st[name] += c.clocks;
      this.total[name] += c.clocks;
      this.frame.clocks[name] += c.clocks;
      if (ins.stage === "present") this.frame.present[name] += c.clocks;
      r.clocks[name] = (r.clocks[name] || 0) + c.clocks;
      if (name === this.machines[0][0]) {
        const key = ins.st ? (ins.st.formKey ??= formKey(ins, c.form)) : formKey(ins, c.form);
        let f = this.forms.get(key);
        if (!f) this.forms.set(key, (f = { count: 0, clocks: 0, src: c.src }));
        f.count++;
        f.clocks += c.clocks;
      }
    }
    const d = dosboxCycles(first);
    this.dosbox += d;
    st.dosbox += d;
    if (!first.known) {
      const key = `${first.form.mnem} ${first.form.sub} (${ins.dis})`;
      this.unknown.set(key, (this.unknown.get(key) || 0) + 1);
    }
  }
  // A plain summary: clocks per machine per stage, top routines and forms.
  summary(frames = 1) {
    const per = (x) => x / frames;
    const machines = Object.fromEntries(this.machines.map(([n, m]) => [n, {
      mhz: m.mhz, clocks: per(this.total[n]),
      stages: Object.fromEntries(STAGES.map((s) => [s, per(this.stages[s][n])])) }]));
    const routines = [...this.routines.entries()].map(([name, r]) => ({ name, stage: r.stage, instructions: per(r.instructions),
      clocks: per(r.clocks[this.machines[0][0]]) })).sort((a, b) => b.clocks - a.clocks);
    const forms = [...this.forms.entries()].map(([form, f]) => ({ form, count: per(f.count), clocks: per(f.clocks), src: f.src }))
      .sort((a, b) => b.clocks - a.clocks);
    return { frames, instructions: per(this.instructions), dosbox: per(this.dosbox),
      stageInstructions: Object.fromEntries(STAGES.map((s) => [s, per(this.stages[s].instructions)])),
      machines, routines, forms, unknown: Object.fromEntries(this.unknown) };
  }
}

// Adds other aggregators' counts into this one (windows of the same run).
Aggregator.prototype.add = function (o) {
  this.instructions += o.instructions;
  this.dosbox += o.dosbox;
  for (const [k, v] of o.unknown) this.unknown.set(k, (this.unknown.get(k) || 0) + v);
  for (const s of STAGES) for (const k of Object.keys(o.stages[s])) this.stages[s][k] += o.stages[s][k];
  for (const k of Object.keys(o.total)) this.total[k] += o.total[k];
  for (const [name, r] of o.routines) {
    let t = this.routines.get(name);
    if (!t) this.routines.set(name, (t = { instructions: 0, stage: r.stage, clocks: {} }));
    t.instructions += r.instructions;
    for (const [m, c] of Object.entries(r.clocks)) t.clocks[m] = (t.clocks[m] || 0) + c;
  }
  for (const [key, f] of o.forms) {
    let t = this.forms.get(key);
    if (!t) this.forms.set(key, (t = { count: 0, clocks: 0, src: f.src }));
    t.count += f.count;
    t.clocks += f.clocks;
  }
  this.marks += o.marks;
  this.frameList.push(...o.frameList);
  return this;
};

// A whole trace file (tests, and re-modelling a saved trace): lines -> summary.
function aggregateText(text, { map, progCS }) {
  const agg = new Aggregator({ map, progCS });
  for (const line of text.split("\n")) { const ins = parseLine(line); if (ins) agg.feed(ins); }
  agg.finish();
  return agg;
}

module.exports = { readMap, routineAt, findRoots, Aggregator, aggregateText, STAGES, STAGE_ROOTS, parseLine,
  readMapFile: (f) => readMap(fs.readFileSync(f, "utf8")) };

// test_parser.js -- the trace parser and the attribution on a short real
// trace (fixture/trace.txt: the first 70 instructions of a /BENCH frame as
// dosbox-debug logged them, from render_frame's entry into asm_gen_view)
// and an excerpt of that build's link map (fixture/map.txt); plus
// interrupts and stage exits on hand-written lines.
"use strict";
const test = require("node:test");
const assert = require("node:assert/strict");
const fs = require("fs");
const path = require("path");
const { fmt } = require("./lines");
const { parseLine } = require(path.join(__dirname, "../../tools/cyclemodel/trace_line"));
const { readMap, routineAt, findRoots, aggregateText } = require(path.join(__dirname, "../../tools/cyclemodel/aggregate"));

const text = fs.readFileSync(path.join(__dirname, "fixture/trace.txt"), "latin1");
const lines = text.split("\n").filter(Boolean);
const map = readMap(fs.readFileSync(path.join(__dirname, "fixture/map.txt"), "utf8"));

test("every fixture line parses; the fixed columns agree with the labelled fields", () => {
  assert.equal(lines.length, 70);
  for (const l of lines) {
    const ins = parseLine(l);
    assert.ok(ins, l);
    for (const r of ["EAX", "ECX", "ESP", "EDI", "DS", "ES", "FS", "SS"])
      assert.equal(ins.regs[r.toLowerCase()], parseInt(l.match(new RegExp(` ${r}:([0-9A-F]+)`))[1], 16), `${r} in ${l}`);
    assert.equal(ins.cs, 0x1ed);
  }
  const first = parseLine(lines[0]);
  assert.deepEqual([first.ip, first.dis, first.len, first.pre.op32], [0x6f7c, "push ebp", 2, true]);
  const load = parseLine(lines[26]);   // mov eax,[ebx+00006C30] with 67h and 66h
  assert.deepEqual([load.len, load.pre.addr32, load.pre.op32, load.res], [8, true, true, "ds:[8194]=00001F35"]);
  assert.equal(parseLine("DEBUG: cpu log LOGCPU.TXT created"), null);
});

test("the link map gives code routines only, named and sorted", () => {
  const names = map.map((e) => e.name);
  assert.ok(names.includes("render_frame(Engine*)"));
  assert.ok(names.includes("asm_gen_view"));
  assert.ok(!names.includes("timer_ticks"), "a data symbol is not a routine");
  assert.ok(!names.includes("not_code_discarded"));
  assert.equal(routineAt(map, 0xb300), "asm_timer.o");   // the ISR before the first global label
  assert.equal(routineAt(map, 0xb380), "asm_pit_clock");
  const { roots, markAddr } = findRoots(map);
  assert.equal(markAddr, 0x6f7c);
  assert.deepEqual([roots.get(0xb3b0), roots.get(0x3800), roots.get(0x39a5), roots.get(0x7178)], ["cast", "fill", "walls", "present"]);
});

test("the fixture is attributed by routine and by stage", () => {
  const agg = aggregateText(text, { map, progCS: 0x1ed });
  assert.equal(agg.instructions, 70);
  assert.equal(agg.dosbox, 70);
  assert.equal(agg.marks, 1);
  assert.equal(agg.routines.get("asm_pit_clock").instructions, 15);       // lines 11-25
  assert.equal(agg.routines.get("plat::bind_aux(Far)").instructions, 6);  // lines 36-41
  assert.equal(agg.stages.cast.instructions, 12);                          // asm_gen_view from line 59
  assert.equal(agg.stages.other.instructions, 58);
  for (const m of Object.keys(agg.total)) assert.ok(agg.total[m] > 70, `${m} charges more than a clock an instruction`);
  assert.equal(agg.unknown.size, 0);
});

test("interrupts count as other; a stage ends when its root returns", () => {
  const L = [
    fmt({ ip: 0x3800, dis: "push ebp", bytes: "66 55", esp: 0x100 }),                 // fill_floor_ceiling entry
    fmt({ ip: 0x3802, dis: "mov  ax,bx", bytes: "89 D8", esp: 0xfc }),
    fmt({ cs: 0xf000, ip: 0x1234, dis: "callback 0008", bytes: "FE 38 08 00", esp: 0xf6 }),  // IRQ: no transfer before it
    fmt({ cs: 0xf000, ip: 0x1238, dis: "iret", bytes: "CF", esp: 0xf6 }),
    fmt({ ip: 0x3804, dis: "pop  ebp", bytes: "66 5D", esp: 0xfc }),
    fmt({ ip: 0x3806, dis: "ret", bytes: "66 C3", esp: 0x100 }),
    fmt({ ip: 0x7000, dis: "mov  ax,bx", bytes: "89 D8", esp: 0x104 }),                // back in the caller
  ].join("\n");
  const agg = aggregateText(L, { map, progCS: 0x1ed });
  assert.equal(agg.stages.fill.instructions, 4);
  assert.equal(agg.stages.other.instructions, 3);
  assert.equal(agg.routines.get("BIOS (DOSBox callbacks)").instructions, 2);
});

test("code in the variants' segment (CS + __variants_paras) is named from the map's .variants section", () => {
  const v = readMap(`.text           0x00000000     0xf7c0 load address 0x00000020
 .text          0x0000e8b0       0x3c obj/asm_dda.o
                0x0000e8b0                asm_view_dda
                0x0000f7c0                __text_size = SIZEOF (.text)
                0x00000f7c                __variants_paras = (__text_size / 0x10)

.variants       0x00000000      0xb20 load address 0x0000f7e0
 *(.variants)
 .variants      0x00000000      0xb19 obj/asm_dda.o
                0x00000b20                __variants_size = SIZEOF (.variants)
`);
  assert.equal(v.variants.paras, 0xf7c);
  assert.equal(findRoots(v).roots.get(0xe8b0), "cast");    // the near entry: the stage's root
  const line = (cs, ip) => fmt({ cs, ip, dis: "nop", bytes: "90", esp: 0x100 });
  const agg = aggregateText([line(0x1ed, 0xe8b0), line(0x1ed + 0xf7c, 0x10), line(0x1ed + 0xf7c + 0x200, 0)].join("\n") + "\n",
    { map: v, progCS: 0x1ed });
  assert.equal(agg.routines.get("asm_dda.o").instructions, 1);
  assert.ok([...agg.routines.keys()].some((k) => /^compiled scalers/.test(k)), "a segment above both is a scaler's");
});

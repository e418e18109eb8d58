// dosboxconf.js -- the one builder of the dosbox.conf files the tools run
// their emulators with (DOSBox-X in dosboxx.js, DOSBox 0.74 in dosbox074.js,
// dosbox-debug in tools/cyclemodel/trace.js):
//   dosboxConf({ cputype, cycles, fpu, machine, quiet, usescancodes, autoexec })
//     cputype, cycles  [cpu] (core=normal always: the timing the tests read)
//     fpu              [cpu] fpu= (DOSBox-X; omitted when undefined)
//     machine          [dosbox] machine= (DOSBox-X)
//     quiet            [mixer] nosound, [speaker] no PC speaker (DOSBox 0.74)
//     usescancodes     [sdl] usescancodes= (DOSBox 0.74's key events)
//     autoexec         the [autoexec] lines
"use strict";

function dosboxConf({ cputype = "386", cycles = "fixed 3000", fpu, machine, quiet = false, usescancodes, autoexec }) {
  const sections = [];
  const section = (name, settings) => {
    const lines = Object.entries(settings).filter(([, v]) => v !== undefined).map(([k, v]) => `${k}=${v}`);
    if (lines.length) sections.push(`[${name}]\n${lines.join("\n")}\n`);
  };
  section("sdl", { usescancodes });
  section("dosbox", { machine });
  section("cpu", { core: "normal", cputype, cycles, fpu });
  if (quiet) {
    section("mixer", { nosound: "true" });
    section("speaker", { pcspeaker: "false" });
  }
  sections.push(`[autoexec]\n${autoexec.join("\n")}\n`);
  return sections.join("");
}

module.exports = { dosboxConf };

// picture.js -- what DOSBox-X has shown, followed from its frame events.
// The emulator sends one at the end of each emulated VGA refresh whose
// picture changed (js-dos sends only changed lines), so what they show is
// the emulated program's progress, however slowly the host runs it:
//   frames  pictures received (any change on the screen)
//   drawn   the view box (layout.json) has held a picture, not one colour:
//           the palette is up after the first frame, the event loop's
//           int 9 and mouse handlers are in place
//   views   changes of the view box since it was first drawn (the view
//           moved, turned, the map came up)
//   faces   changes of the face box since then: the face steps every
//           FACE_TICKS of the game's timer ticks, the one clock of
//           emulated time a running program shows (none while paused)
// The emulator exposes no clock of its own: its sound is paced by the host
// and its key times are host times (measured at cycles=fixed 1000000).
"use strict";

class Picture {
  // layout(): the EXE's geometry (layout.js), asked for at the first frame.
  constructor(ci, layout) {
    this.ci = ci;
    this.layout = layout;
    this.frames = 0;
    this.views = 0;
    this.faces = 0;
    this.drawn = false;
    this.error = null;
  }

  frame(rgb) {
    ++this.frames;
    const g = this.geometry();
    const width = this.ci.width(), scale = width / (g?.screen.w ?? 0);
    if (!g || !Number.isInteger(scale) || this.ci.height() !== g.screen.h * scale) return;
    const view = region(rgb, width, scale, g.view), face = region(rgb, width, scale, g.face);
    if (this.drawn) {
      this.views += view.hash !== this.view;
      this.faces += face.hash !== this.face;
    } else if (view.uniform) return;
    this.drawn = true;
    this.view = view.hash;
    this.face = face.hash;
  }

  geometry() {
    if (this.g === undefined) {
      try { this.g = this.layout(); } catch (e) { this.g = null; this.error = e.message; }
    }
    return this.g;
  }

  describe() {
    const state = this.drawn ? `the view drawn, ${this.views} view changes, ${this.faces} face frames` : "the view not drawn";
    return `${this.frames} pictures, ${state}${this.error ? ` (${this.error})` : ""}`;
  }
}

// A hash of box (frame pixels) on the RGB screen, one sample per frame
// pixel, and whether the box is one colour.
function region(rgb, width, scale, box) {
  let hash = 2166136261, first = -1, uniform = true;
  for (let y = box.y; y < box.y + box.h; y++)
    for (let x = box.x; x < box.x + box.w; x++) {
      const o = (y * scale * width + x * scale) * 3;
      const c = (rgb[o] << 16) | (rgb[o + 1] << 8) | rgb[o + 2];
      if (first < 0) first = c;
      uniform &&= c === first;
      hash = Math.imul(hash ^ c, 16777619);
    }
  return { hash: hash >>> 0, uniform };
}

module.exports = { Picture };

#!/usr/bin/env python3
"""Writes the shipped scenes data/FIG1.SCN, data/DEMO.SCN and data/HARD.SCN.

Deterministic: the maps are laid out from rectangles below, so rerunning the
script reproduces the committed files byte for byte.  Each map is checked
before it is written: every open cell is reachable from the start.
Usage: tools/mkscenes.py [DATA_DIR] (--help: the usage)
"""
import os
import sys

N = 64
TEXTURES = ["BRICK", "WOOD", "STONE", "METAL", "MARBLE", "TILE", "MOSS", "PANEL",
            "GRATE", "SLATE", "COPPER", "CIRCUIT", "CHECKER", "PLANKS", "ROCK", "DOOR"]
BRICK, WOOD, STONE, METAL, MARBLE, TILE, MOSS, PANEL, GRATE, SLATE, COPPER, \
    CIRCUIT, CHECKER, PLANKS, ROCK, DOOR = range(1, 17)
CELL_CHARS = ".123456789ABCDEFG"


class Map:
    def __init__(self, fill):
        self.c = [[fill] * N for _ in range(N)]

    def set(self, x, y, style):
        self.c[y][x] = style

    def carve(self, x0, y0, x1, y1):
        for y in range(y0, y1 + 1):
            for x in range(x0, x1 + 1):
                self.c[y][x] = 0

    def room(self, x0, y0, x1, y1, style):
        """Opens the rectangle and faces the walls around it with `style`."""
        self.carve(x0, y0, x1, y1)
        for y in range(max(y0 - 1, 0), min(y1 + 2, N)):
            for x in range(max(x0 - 1, 0), min(x1 + 2, N)):
                if self.c[y][x]:
                    self.c[y][x] = style

    def pillars(self, x0, y0, x1, y1, step, style):
        for y in range(y0, y1 + 1, step):
            for x in range(x0, x1 + 1, step):
                self.c[y][x] = style

    def reachable_from(self, sx, sy):
        seen, todo = {(sx, sy)}, [(sx, sy)]
        while todo:
            x, y = todo.pop()
            for nx, ny in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
                if 0 <= nx < N and 0 <= ny < N and not self.c[ny][nx] and (nx, ny) not in seen:
                    seen.add((nx, ny))
                    todo.append((nx, ny))
        return seen

    def check(self, sx, sy):
        assert not self.c[sy][sx], "start in a wall"
        seen = self.reachable_from(sx, sy)
        opened = {(x, y) for y in range(N) for x in range(N) if not self.c[y][x]}
        assert opened == seen, "unreachable cells: %s" % sorted(opened - seen)[:8]

    def styles(self):
        return sorted({s for row in self.c for s in row if s})

    def lines(self):
        return ["".join(CELL_CHARS[s] for s in row) for row in self.c]


# Fog fills the floor and the ceiling with the fog colour (grey ramp shade
# 11, src/render/effects.cpp), so that far walls fade into the same grey.
FOG_FILL = 16 + 11


def scene_text(header, name, start, effects, m):
    sx, sy, deg = start
    fill = FOG_FILL if "fog" in effects.split() else None
    m.check(sx, sy)
    out = ["# " + h if h else "#" for h in header]
    out += ["", "scene " + name,
            "start %d %d %s" % (sx * 64 + 32, sy * 64 + 32, deg),
            "floor %d" % (fill or 8), "ceiling %d" % (fill or 0), "effects " + effects]
    out += ["texture %d %s.PCX" % (s, TEXTURES[s - 1]) for s in m.styles()]
    out += ["map"] + m.lines()
    return "\n".join(out) + "\n"


def fig1():
    m = Map(BRICK)
    m.carve(1, 1, 6, 4)
    m.set(7, 2, WOOD)
    header = [
        "FIG1.SCN -- the seed article's Figure 1: a small room enclosed by brick",
        "(style 1) with one wooden cube (style 2) set into the east wall.",
        "The POV starts at (96,96), the middle of cell (1,1), facing east.",
        "Everything outside the room is solid brick.",
    ]
    return scene_text(header, "Figure 1", (1, 1, 0), "textures floorceil face", m)


def demo():
    m = Map(BRICK)
    # The spine: three long corridors, north, south and down the middle.
    m.room(2, 4, 61, 4, PANEL)          # 60 cells west to east; the start looks down it
    m.room(2, 60, 61, 60, WOOD)         # 60 cells along the south wall
    m.room(2, 5, 2, 59, STONE)          # 55 cells down the west side
    m.room(32, 5, 32, 38, METAL)        # 34 cells down the middle
    # Marble hall with checkered pillars, open to the north corridor and the west side.
    m.room(6, 8, 26, 22, MARBLE)
    m.pillars(9, 11, 23, 19, 4, CHECKER)
    m.carve(16, 5, 16, 7)
    m.carve(3, 15, 5, 15)
    m.carve(27, 15, 31, 15)
    # Moss room and grate room off the north corridor.
    m.room(37, 8, 49, 16, MOSS)
    m.carve(43, 5, 43, 7)
    m.carve(33, 12, 36, 12)
    m.room(54, 8, 61, 20, GRATE)
    m.carve(57, 5, 57, 7)
    m.pillars(57, 14, 58, 14, 1, GRATE)
    # Circuit lab east of the middle corridor, with a copper vault beyond it.
    m.room(36, 22, 50, 30, CIRCUIT)
    m.carve(33, 26, 35, 26)
    m.room(54, 24, 61, 32, COPPER)
    m.carve(51, 28, 53, 28)
    m.carve(57, 21, 57, 23)
    # Slate room off the west side, with a dead end behind it closed by a door.
    m.room(6, 26, 20, 34, SLATE)
    m.carve(3, 30, 5, 30)
    m.room(21, 30, 28, 30, PLANKS)      # dead end
    m.set(29, 30, DOOR)
    # Tile hall in the south-east: pillars of rock, open to the south corridor.
    m.room(36, 36, 59, 56, TILE)
    m.pillars(39, 39, 56, 53, 5, ROCK)
    m.carve(32, 39, 32, 42)             # the middle corridor turns into the hall
    m.carve(33, 42, 35, 42)
    m.carve(47, 57, 47, 59)
    # South-west: a planked zig-zag with dead ends and doors.
    m.room(6, 40, 28, 40, PLANKS)
    m.carve(3, 40, 5, 40)
    m.room(28, 41, 28, 52, PLANKS)
    m.room(10, 52, 27, 52, PLANKS)
    m.room(10, 44, 10, 51, PLANKS)      # dead end north
    m.set(10, 43, DOOR)
    m.room(14, 56, 24, 56, WOOD)        # dead end east, reached from the south corridor
    m.carve(14, 57, 14, 59)
    m.set(25, 56, DOOR)
    m.room(20, 44, 24, 48, DOOR)        # a closet of doors off the zig-zag
    m.carve(22, 49, 22, 51)
    assert len(m.styles()) == 16
    header = [
        "DEMO.SCN -- a 64 x 64 maze to walk with the arrow keys, using all 16 styles.",
        "Long corridors run along the north (60 cells, panels), the south (60 cells,",
        "wood) and the west side (stone), with a metal corridor down the middle.",
        "Halls: marble with checkered pillars (north-west), tile with rock pillars",
        "(south-east).  Rooms: moss, grate, circuit, copper, slate.  A planked",
        "zig-zag in the south-west ends in doors.  Brick encloses everything.",
        "The start looks east down the north corridor.",
    ]
    return scene_text(header, "Demo maze", (3, 4, 0), DEMO_EFFECTS, m), m


DEMO_EFFECTS = "textures floorceil face"
# The demo maze under other effect sets (docs/effects.md): same map and start,
# another effects line.  8.3 name, the title (at most 31 characters,
# src/base/scene.cpp), what it shows, effects.
DEMO_SETS = [
    ("DEMOFLAT.SCN", "Demo maze, flat walls", "flat-coloured walls (no textures)", "floorceil face"),
    ("DEMOSHAD.SCN", "Demo maze, distance shading", "distance shading", "textures floorceil shading face"),
    ("DEMOSIDE.SCN", "Demo maze, darker Y walls", "Y walls one light level darker", "textures floorceil sidelight face"),
    ("DEMOLIT.SCN", "Demo maze, shading + sidelight", "shading and sidelight", "textures floorceil shading sidelight face"),
    ("DEMOFLSH.SCN", "Demo maze, flat walls lit", "flat walls with shading and sidelight", "floorceil shading sidelight face"),
    ("DEMOFOG.SCN", "Demo maze in grey fog", "walls fading into grey fog, floor and ceiling grey", "textures floorceil fog face"),
    ("DEMOBARE.SCN", "Demo maze, bare walls", "textured walls only: no floor or ceiling fill, no face", "textures"),
]


def demo_set(name, title, what, effects, m):
    header = [
        "%s -- the demo maze (DEMO.SCN's map and start) with %s:" % (name, what),
        "effects %s.  Written by tools/mkscenes.py; see docs/effects.md." % effects,
    ]
    return scene_text(header, title, (3, 4, 0), effects, m)


def hard():
    m = Map(BRICK)
    m.carve(1, 1, 60, 1)                # 60 cells along x, against the north edge wall
    m.carve(1, 2, 1, 60)                # 60 cells along y, against the west edge wall
    m.carve(30, 0, 30, 0)               # a notch through the north edge: rays leave the map
    m.room(4, 4, 62, 60, BRICK)
    m.carve(2, 30, 3, 30)
    m.carve(30, 2, 30, 3)
    m.carve(63, 36, 63, 44)             # the east edge is open here
    m.carve(4, 62, 60, 62)              # along the south edge wall
    m.carve(10, 61, 10, 61)
    m.pillars(6, 6, 26, 26, 4, WOOD)    # single-cell pillars
    for i in range(12):                 # cube chains touching only at corners
        m.set(36 + i, 6 + i, STONE)
        m.set(34 + i, 56 - i, METAL)
        m.set(8 + i, 36 + i, MARBLE)
    m.set(6, 50, TILE)                  # pillars next to the diagonals
    m.set(20, 40, TILE)
    header = [
        "HARD.SCN -- the casting hard cases.",
        "Corridors 60 cells long along x (row 1) and along y (column 1), both",
        "against walls on the map edge.  A hall of single-cell wood pillars,",
        "diagonal chains of stone, metal and marble cubes touching only at their",
        "corners, a corridor along the south edge (row 62), a notch in the north",
        "edge wall at (30,0) and an unwalled stretch of the east edge (column 63,",
        "rows 36..44) where rays leave the map.",
        "The start is in the hall facing the stone chain.",
    ]
    return scene_text(header, "Hard cases", (30, 17, 0), "textures floorceil face", m)


USAGE = """usage: tools/mkscenes.py [DATA_DIR]
Writes the shipped scenes (FIG1.SCN, DEMO.SCN, HARD.SCN, DEMO*.SCN) into
DATA_DIR (default: data/ beside tools/)."""


def arguments(argv):
    """The output directory; -h/--help: usage, exit 0; anything else wrong: exit 1."""
    if argv[:1] in (["-h"], ["--help"]):
        print(USAGE)
        sys.exit(0)
    if len(argv) > 1 or (argv and argv[0].startswith("-")):
        sys.exit(f"mkscenes.py: {'unknown option ' + argv[0] if argv[0].startswith('-') else 'one DATA_DIR at most'}\n{USAGE}")
    return argv[0] if argv else os.path.join(os.path.dirname(__file__), "..", "data")


def main():
    out = arguments(sys.argv[1:])
    demo_text, demo_map = demo()
    scenes = [("FIG1.SCN", fig1()), ("DEMO.SCN", demo_text), ("HARD.SCN", hard())]
    scenes += [(name, demo_set(name, title, what, fx, demo_map)) for name, title, what, fx in DEMO_SETS]
    for name, text in scenes:
        with open(os.path.join(out, name), "w", newline="\n") as f:
            f.write(text)


if __name__ == "__main__":
    main()

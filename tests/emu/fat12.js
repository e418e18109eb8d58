// fat12.js -- a 360 KB FAT12 floppy image built in memory (no mkfs here),
// for DOSBox-X's IMGMOUNT: files laid out in contiguous clusters, then a
// FILL.BIN that takes all but `freeClusters` of the rest (1 KB clusters).
// A file's `attr` is its directory entry's attribute byte (default 20h,
// archive; 21h read-only too).  The root directory holds ROOT_ENTRIES
// entries, FILL.BIN's included: 111 files fill it.
"use strict";

const SECTOR = 512, PER_CLUSTER = 2, TOTAL = 720, FAT_SECTORS = 2, ROOT_ENTRIES = 112;
const ROOT_AT = 1 + 2 * FAT_SECTORS, DATA_AT = ROOT_AT + (ROOT_ENTRIES * 32) / SECTOR;
const CLUSTERS = (TOTAL - DATA_AT) / PER_CLUSTER, CLUSTER = SECTOR * PER_CLUSTER;

function floppy(files, freeClusters) {
  const img = Buffer.alloc(TOTAL * SECTOR);
  const b = img;
  b.set([0xEB, 0x3C, 0x90], 0);
  b.write("RAYCASTR", 3, "latin1");
  b.writeUInt16LE(SECTOR, 11); b[13] = PER_CLUSTER; b.writeUInt16LE(1, 14); b[16] = 2;
  b.writeUInt16LE(ROOT_ENTRIES, 17); b.writeUInt16LE(TOTAL, 19); b[21] = 0xFD;
  b.writeUInt16LE(FAT_SECTORS, 22); b.writeUInt16LE(9, 24); b.writeUInt16LE(2, 26);
  b.writeUInt16LE(0xAA55, 510);
  const fat = new Array(CLUSTERS + 2).fill(0);
  fat[0] = 0xFFD; fat[1] = 0xFFF;
  let next = 2, entry = 0;
  const add = (name, contents, attr = 0x20) => {
    const n = Math.max(1, Math.ceil(contents.length / CLUSTER)), first = next;
    for (let i = 0; i < n; ++i) fat[first + i] = i === n - 1 ? 0xFFF : first + i + 1;
    contents.copy(img, (DATA_AT + (first - 2) * PER_CLUSTER) * SECTOR);
    next += n;
    const [base, ext = ""] = name.split(".");
    const d = ROOT_AT * SECTOR + 32 * entry++;
    img.write(base.padEnd(8) + ext.padEnd(3), d, "latin1");
    img[d + 11] = attr;
    img.writeUInt16LE(0x5000, d + 22); img.writeUInt16LE(0x5A21, d + 24);   // 10:00, 2025-01-01
    img.writeUInt16LE(contents.length ? first : 0, d + 26);
    img.writeUInt32LE(contents.length, d + 28);
  };
  if (files.length >= ROOT_ENTRIES) throw new Error(`${files.length} files: the root directory holds ${ROOT_ENTRIES - 1} and FILL.BIN`);
  for (const f of files) add(f.name, f.contents, f.attr);
  add("FILL.BIN", Buffer.alloc((CLUSTERS + 2 - next - freeClusters) * CLUSTER, 0x55));
  for (let copy = 0; copy < 2; ++copy)
    for (let c = 0; c < fat.length; c += 2) {
      const v = fat[c] | ((fat[c + 1] ?? 0) << 12), at = (1 + copy * FAT_SECTORS) * SECTOR + (c / 2) * 3;
      img[at] = v & 0xFF; img[at + 1] = (v >> 8) & 0xFF; img[at + 2] = (v >> 16) & 0xFF;
    }
  return img;
}

module.exports = { floppy, CLUSTER, ROOT_ENTRIES };

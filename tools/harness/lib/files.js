// files.js -- what goes onto the emulated C: drive.
"use strict";
const fs = require("fs");
const path = require("path");

// [{path, contents}] for the EXE at C:\NAME.EXE and every file under dataDir
// at C:\DATA\...; names keep their case (DOSBox matches them regardless).
function driveFiles(exe, dataDir) {
  const files = [{ path: path.basename(exe).toUpperCase(), contents: fs.readFileSync(exe) }];
  if (dataDir) walk(dataDir, "DATA", files);
  return files;
}

// [{path, contents}] for every file under dir, at the same place on C: --
// a directory laid out as a user would unpack it (e.g. RAYCASTR.ZIP).
function dirFiles(dir) {
  const files = [];
  walk(dir, "", files);
  return files;
}

// opts.drive (a directory) or else opts.exe + opts.data; then opts.files
// ([{path, contents}], e.g. malformed inputs) on top, replacing same paths.
function driveFor({ drive, exe, data, files: extra = [] }) {
  const files = drive ? dirFiles(drive) : driveFiles(exe, data);
  const key = (p) => p.toUpperCase();
  const replaced = new Set(extra.map((f) => key(f.path)));
  return [...files.filter((f) => !replaced.has(key(f.path))), ...extra];
}

function walk(dir, prefix, files) {
  for (const e of fs.readdirSync(dir, { withFileTypes: true })) {
    const full = path.join(dir, e.name);
    const rel = prefix ? `${prefix}/${e.name}` : e.name;
    if (e.isDirectory()) walk(full, rel, files);
    else files.push({ path: rel, contents: fs.readFileSync(full) });
  }
}

module.exports = { driveFiles, dirFiles, driveFor };

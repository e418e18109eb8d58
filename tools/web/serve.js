#!/usr/bin/env node
// serve.js -- a tiny static server for the web page (build/web/): files
// under ROOT on 127.0.0.1 only, GET and HEAD, no directory listings.
// Browsers fetch the emulator's .wasm and the DOS files, which they refuse
// to do from file://, hence a server at all.
//   node serve.js [ROOT] [--port N]   (0 or none: a free port)
// Prints "serving ROOT at http://127.0.0.1:PORT/" once it listens; stops
// on Ctrl-C (SIGINT) or SIGTERM.  Also a module: start(root, port) -> server.
"use strict";
const fs = require("fs");
const http = require("http");
const path = require("path");

const TYPES = {
  ".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8",
  ".json": "application/json", ".wasm": "application/wasm", ".css": "text/css",
  ".png": "image/png", ".txt": "text/plain; charset=utf-8", ".md": "text/plain; charset=utf-8",
};

function handler(root) {
  return (req, res) => {
    const send = (code, body, type = "text/plain; charset=utf-8") => {
      res.writeHead(code, { "Content-Type": type, "Cache-Control": "no-cache" });
      res.end(req.method === "HEAD" ? undefined : body);
    };
    if (req.method !== "GET" && req.method !== "HEAD") return send(405, "GET or HEAD only\n");
    let rel;
    try { rel = decodeURIComponent(new URL(req.url, "http://x").pathname); } catch { return send(400, "bad path\n"); }
    const file = path.join(root, rel.endsWith("/") ? rel + "index.html" : rel);
    if (file !== root && !file.startsWith(root + path.sep)) return send(403, "outside the root\n");
    fs.stat(file, (err, st) => {
      if (err || !st.isFile()) {
        console.error(`serve.js: 404 ${rel}`);
        return send(404, `no ${rel}\n`);
      }
      // no-cache: the browser keeps the file but asks each time; an
      // unchanged one costs a 304 and no body (the .wasm is 7.9 MB).
      const etag = `"${st.size.toString(16)}-${Math.floor(st.mtimeMs).toString(16)}"`;
      const headers = { "Cache-Control": "no-cache", ETag: etag, "Last-Modified": st.mtime.toUTCString() };
      if (req.headers["if-none-match"] === etag) {
        res.writeHead(304, headers);
        return res.end();
      }
      res.writeHead(200, {
        ...headers, "Content-Type": TYPES[path.extname(file).toLowerCase()] ?? "application/octet-stream",
        "Content-Length": st.size,
      });
      if (req.method === "HEAD") return res.end();
      fs.createReadStream(file).pipe(res);
    });
  };
}

// Resolves to the listening server; server.url is its address.
function start(root, port = 0) {
  const abs = path.resolve(root);
  const server = http.createServer(handler(abs));
  return new Promise((resolve, reject) => {
    server.once("error", reject);
    server.listen(port, "127.0.0.1", () => {
      server.url = `http://127.0.0.1:${server.address().port}/`;
      resolve(server);
    });
  });
}

// The command line.  The page's folder ships this file alone (build/web/,
// RAYCASTR-WEB.ZIP), so it parses its own: -h/--help usage on stdout, exit 0;
// anything else wrong: the reason and usage on stderr, exit 1.
const USAGE = `usage: node serve.js [ROOT] [--port N]
Serves ROOT (default: this file's folder) on 127.0.0.1, port N (0 or none:
a free one), until Ctrl-C.`;
function options(argv) {
  const refuse = (why) => { process.stderr.write(`serve.js: ${why}\n${USAGE}\n`); process.exit(1); };
  let r;
  try {
    r = require("util").parseArgs({ args: argv, allowPositionals: true, strict: true,
      options: { port: { type: "string", default: "0" }, help: { type: "boolean", short: "h" } } });
  } catch (e) { refuse(e.message.replace(/\. To specify a positional.*$/s, "")); }
  if (r.values.help) { process.stdout.write(`${USAGE}\n`); process.exit(0); }
  const port = Number(r.values.port);
  if (!/^\d+$/.test(r.values.port) || port > 65535) refuse(`--port ${r.values.port} is not a port number`);
  if (r.positionals.length > 1) refuse("one ROOT at most");
  const root = r.positionals[0] ?? __dirname;
  if (!fs.existsSync(path.join(root, "index.html"))) refuse(`${root} has no index.html`);
  return { port, root };
}

if (require.main === module) {
  const { port, root } = options(process.argv.slice(2));
  start(root, port).then((server) => {
    console.log(`serving ${path.resolve(root)} at ${server.url}  (Ctrl-C stops)`);
    const stop = () => { server.close(() => process.exit(0)); server.closeAllConnections(); };
    process.on("SIGINT", stop);
    process.on("SIGTERM", stop);
  }, (e) => {
    console.error(`serve.js: ${e.message}${e.code === "EADDRINUSE" ? " (another port: --port N, or PORT=N tools/dev.sh web)" : ""}`);
    process.exit(1);
  });
}

module.exports = { start };

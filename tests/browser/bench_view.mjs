// SPDX-License-Identifier: MIT
// Benchmark of `ovaldem view` (not part of ctest):
//  1. the cost of watching: a case run live with nobody watching, then with
//     a page following every frame; the shear's wall time from each run's
//     summary.json, and their ratio;
//  2. what a frame costs over HTTP (render, PNG, transfer) for viewport
//     boxes and zooms, median of 9 requests, on a directory of states.
//
//   node bench_view.mjs OVALDEM CASE.toml STATES_DIR
import { mkdtempSync, readFileSync } from "node:fs";
import os from "node:os";
import path from "node:path";
import { launchChromium, startServer } from "./serve.mjs";

const [ovaldem, caseFile, statesDir] = process.argv.slice(2);
if (!statesDir) {
  console.error("usage: node bench_view.mjs OVALDEM CASE.toml STATES_DIR");
  process.exit(2);
}

async function waitDone(base) {
  for (;;) {
    const s = await (await fetch(base + "api/status")).json();
    if (s.run.state !== "running") return s;
    await new Promise((r) => setTimeout(r, 250));
  }
}

async function liveRun(watch) {
  const out = mkdtempSync(path.join(os.tmpdir(), "ovaldem-bench-view-"));
  const server = await startServer(ovaldem, [caseFile, "--out", out]);
  let browser = null, shown = 0;
  try {
    if (watch) {
      browser = await launchChromium();
      const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
      await page.goto(server.base);
      await page.check("#panel");
      await waitDone(server.base);
      shown = await page.evaluate(() => window.ovaldemView.framesShown);
    } else {
      await waitDone(server.base);
    }
  } finally {
    if (browser) await browser.close();
    await server.stop();
  }
  const summary = JSON.parse(readFileSync(path.join(out, "summary.json"), "utf8"));
  return { prepare: summary.prepare_wall_s, shear: summary.shear_wall_s, shown };
}

const alone = await liveRun(false);
const watched = await liveRun(true);
console.log(`live run of ${path.basename(caseFile)}: prepare + shear wall time`);
console.log(`  nobody watching      ${alone.prepare.toFixed(1)} + ${alone.shear.toFixed(1)} s`);
console.log(`  a page following     ${watched.prepare.toFixed(1)} + ${watched.shear.toFixed(1)} s (${watched.shown} frames shown)`);
console.log(`  ratio (watched / alone): prepare ${(watched.prepare / alone.prepare).toFixed(3)}, shear ${(watched.shear / alone.shear).toFixed(3)}`);

const server = await startServer(ovaldem, [statesDir, "--out", mkdtempSync(path.join(os.tmpdir(), "ovaldem-bench-view-"))]);
try {
  const info = await (await fetch(server.base + "api/info")).json();
  const last = info.frames - 1;
  const time = async (query) => {
    const ms = [];
    for (let k = 0; k < 9; k++) {
      const t0 = performance.now();
      const r = await fetch(server.base + query);
      await r.arrayBuffer();
      if (!r.ok) throw new Error(`${query}: ${r.status}`);
      ms.push(performance.now() - t0);
    }
    return ms.sort((a, b) => a - b)[4];
  };
  console.log(`frames over HTTP (${info.title}, frame ${last}; median of 9):`);
  for (const [label, q] of [
    ["viewport 1280x900", `api/frame?index=${last}&width=1280&height=900`],
    ["viewport 1920x1080", `api/frame?index=${last}&width=1920&height=1080`],
    ["viewport 1920x1080, zoom 8", `api/frame?index=${last}&width=1920&height=1080&zoom=8&cx=40&cy=50`],
    ["viewport 1920x1080, panel", `api/frame?index=${last}&width=1920&height=1080&panel=1`],
    ["figure 3000 px (zlib 6)", `api/figure?index=${last}&width=3000`],
  ]) console.log(`  ${label.padEnd(30)} ${(await time(q)).toFixed(1)} ms`);
} finally {
  await server.stop();
}

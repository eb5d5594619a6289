// SPDX-License-Identifier: MIT
// A screenshot of `ovaldem view` during a live run (for media/ and
// docs/viewer.md): the case runs until its shear is `fraction` done, with the
// stress-strain panel on, and the page is captured while the run goes on.
//
//   node screenshot.mjs OVALDEM CASE.toml OUT.png [FRACTION=0.5] [WIDTHxHEIGHT=1600x1000]
import { mkdtempSync } from "node:fs";
import os from "node:os";
import path from "node:path";
import { launchChromium, startServer } from "./serve.mjs";

const [ovaldem, caseFile, outPng, fractionText = "0.5", size = "1600x1000"] = process.argv.slice(2);
if (!outPng) {
  console.error("usage: node screenshot.mjs OVALDEM CASE.toml OUT.png [FRACTION] [WIDTHxHEIGHT]");
  process.exit(2);
}
const fraction = Number(fractionText);
const [width, height] = size.split("x").map(Number);
const runDir = mkdtempSync(path.join(os.tmpdir(), "ovaldem-screenshot-"));
const server = await startServer(ovaldem, [caseFile, "--out", runDir]);
const browser = await launchChromium();
try {
  const page = await browser.newPage({ viewport: { width, height }, deviceScaleFactor: 1 });
  await page.goto(server.base);
  await page.waitForFunction(() => window.ovaldemView && window.ovaldemView.info);
  await page.check("#panel");
  console.log(`waiting for the shear to be ${100 * fraction}% done (the preparation comes first) ...`);
  await page.waitForFunction((f) => {
    const s = document.getElementById("run-state").textContent;
    const m = s.match(/^running: shear (\d+)%/);
    return m && Number(m[1]) >= 100 * f;
  }, fraction, { timeout: 0, polling: 500 });
  await page.waitForFunction(() => { const v = window.ovaldemView; return v.frame && v.frame.sheared && v.frame.panel && !v.inflight; });
  await page.waitForTimeout(300);
  await page.screenshot({ path: outPng });
  console.log(`wrote ${outPng}`);
} finally {
  await browser.close();
  await server.stop();
}

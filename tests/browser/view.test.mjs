// SPDX-License-Identifier: MIT
// End-to-end test of `ovaldem view` in a real headless browser (Debian's
// chromium driven by playwright-core).
// Saved states: load the page, recolour, zoom with the wheel, pan by
// dragging, move the slider, and check each time that the image on the page
// changed and equals, pixel for pixel, what `ovaldem render` makes of the
// same state with the same options; toggle the panel, save a figure, make a
// movie.
// A live run (started paused): Run on the page, frames arrive without a
// reload while the solver runs, the last one equals the final state's render.
//
//   node view.test.mjs OVALDEM STATES_DIR CASE.toml SCRATCH_DIR
import { execFileSync } from "node:child_process";
import { mkdirSync, readFileSync, readdirSync } from "node:fs";
import path from "node:path";
import { launchChromium, samePixels, shownFrame, startServer } from "./serve.mjs";

const [ovaldem, statesDir, liveCase, scratch] = process.argv.slice(2);
if (!scratch) {
  console.error("usage: node view.test.mjs OVALDEM STATES_DIR CASE.toml SCRATCH_DIR");
  process.exit(2);
}
mkdirSync(scratch, { recursive: true });
const states = readdirSync(statesDir).filter((f) => f.endsWith(".bin") || f.endsWith(".state")).sort();

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) failures++;
}

const browser = await launchChromium();

// A page on `base`, with its problems collected and the helpers below.
async function openPage(base, address = base) {
  const problems = [];
  const page = await browser.newPage({ viewport: { width: 1200, height: 900 }, deviceScaleFactor: 1 });
  page.on("pageerror", (e) => problems.push("page error: " + e.message));
  page.on("console", (m) => { if (m.type() === "error") problems.push("console: " + m.text()); });
  page.on("request", (r) => { if (!r.url().startsWith(base) && !r.url().startsWith("blob:") && !r.url().startsWith("data:")) problems.push("external request: " + r.url()); });
  let loads = 0;
  page.on("load", () => loads++);
  // Waits for the page to show a frame that satisfies `predicate(info)`.
  const shown = async (predicate, what) => {
    await page.waitForFunction(`(() => { const f = window.ovaldemView.frame;
      return f && !window.ovaldemView.inflight && !window.ovaldemView.dirty && (${predicate})(f); })()`,
      null, { timeout: 30000 }).catch(() => { throw new Error("the page never showed " + what); });
    return page.evaluate(() => window.ovaldemView.frame);
  };

  // The shown image's pixels, and whether it is drawn 1:1 (not stretched).
  const pixelsOf = (selector) => page.evaluate(async (sel) => {
    const img = document.querySelector(sel);
    await img.decode();
    const c = document.createElement("canvas");
    c.width = img.naturalWidth; c.height = img.naturalHeight;
    const g = c.getContext("2d");
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let h = 2166136261;
    for (let i = 0; i < d.length; i += 7) h = Math.imul(h ^ d[i], 16777619) >>> 0;
    return { w: c.width, h: c.height, shownWidth: img.getBoundingClientRect().width, hash: h };
  }, selector);

  // What a shown frame was asked with, as `ovaldem render` options.
  const renderLike = (info, asked, name, state, title) => {
    const q = new URL(asked, base).searchParams, out = path.join(scratch, name + ".png");
    const args = ["render", state, "-o", out, "--width", String(info.figure_width),
                  "--color-by", q.get("color"), "--colormap", q.get("cmap")];
    if (q.get("arrows") === "1") args.push("--arrows");
    if (q.get("outline") === "0") args.push("--no-outline");
    if (q.has("zoom")) args.push("--zoom", q.get("zoom"), "--centre", `${q.get("cx")},${q.get("cy")}`);
    if (q.has("lo")) args.push("--range", `${q.get("lo")}:${q.get("hi")}`);
    if (title) args.push("--title", title);
    execFileSync(ovaldem, args, { stdio: "ignore" });
    return out;
  };
  // The shown frame against `ovaldem render` of its state with its options:
  // the image, its info and its URL taken together (shownFrame), so that a
  // newer frame (a layout change asks for one) is compared with its own.
  const matches = async (info, name, state = null, title = null) => {
    const shot = await shownFrame(page);
    const file = renderLike(shot.info, shot.url, name, state ?? path.join(statesDir, states[shot.info.index]), title);
    const r = await samePixels(page, shot.png, "data:image/png;base64," + readFileSync(file).toString("base64"));
    check(r.sameSize && r.differ === 0 && shot.info.index === info.index,
          `${name}: the shown image equals ovaldem render's (frame ${shot.info.index + 1}, ${JSON.stringify(r)})`);
  };

  await page.goto(address);
  const done = () => check(problems.length === 0 && loads === 1,
    `no reloads, page errors, console errors or external requests (loads ${loads})` + (problems.length ? ": " + problems.join("; ") : ""));
  return { page, shown, pixelsOf, matches, done };
}

async function savedStates() {
  const server = await startServer(ovaldem, [statesDir, "--out", path.join(scratch, "saved")]);
  try {
    const { page, shown, pixelsOf, matches, done } = await openPage(server.base);

  let info = await shown("(f) => true", "a first frame");
  check(info.index === states.length - 1, `first frame is the last state (${info.index})`);
  let px = await pixelsOf("#frame");
  check(px.w === px.shownWidth, `drawn 1:1 at the viewport's size (${px.w} px image, ${px.shownWidth} px on the page)`);
  check(px.h <= 900 && px.w <= 1200 && px.h > 500, `fits the viewport (${px.w} x ${px.h})`);
  await matches(info, "first");
  let last = px.hash;

  // Recolour.
  await page.selectOption("#color", "rotation");
  await page.selectOption("#cmap", "coolwarm");
  info = await shown("(f) => f.quantity === 'rotation' && window.ovaldemView.lastUrl.includes('cmap=coolwarm')", "the rotation");
  px = await pixelsOf("#frame");
  check(px.hash !== last, "recolouring changed the image");
  last = px.hash;
  await matches(info, "recoloured");

  // Zoom with the wheel over the middle of the cell.
  const box = await page.locator("#frame").boundingBox();
  const cx = box.x + (info.cell[0] + info.cell[2]) / 2, cy = box.y + (info.cell[1] + info.cell[3]) / 2;
  await page.mouse.move(cx, cy);
  await page.mouse.wheel(0, -600);
  info = await shown("(f) => f.zoom > 1.5", "a zoomed frame");
  px = await pixelsOf("#frame");
  check(px.hash !== last, `zooming changed the image (zoom ${info.zoom})`);
  check(px.w === px.shownWidth, "the zoomed frame is re-rendered at full resolution, not stretched");
  last = px.hash;
  await matches(info, "zoomed");

  // Pan by dragging.
  const before = info.window_mm;
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await page.mouse.move(cx + 60, cy + 40, { steps: 8 });
  await page.mouse.up();
  info = await shown(`(f) => f.window_mm[0] !== ${before[0]}`, "a panned frame");
  // 60 px to the right at the frame's scale (the window stays inside the cell).
  const expected = Math.max(0, before[0] - 60 * 1e3 * info.metres_per_pixel);
  check(Math.abs(info.window_mm[0] - expected) < 1e-3,
        `dragging 60 px right moved the window left by as much (${before[0]} -> ${info.window_mm[0]} mm, expected ${expected.toFixed(4)})`);
  px = await pixelsOf("#frame");
  check(px.hash !== last, "panning changed the image");
  last = px.hash;
  await matches(info, "panned");

  // The timeline slider.
  await page.$eval("#timeline", (el) => { el.value = 0; el.dispatchEvent(new Event("input")); });
  info = await shown("(f) => f.index === 0", "frame 0");
  px = await pixelsOf("#frame");
  check(px.hash !== last, "moving the slider changed the image");
  last = px.hash;
  await matches(info, "slider");

  // The address keeps the view: a second page opened on it shows the same frame.
  const second = await openPage(server.base, page.url());
  const again = await second.shown("(f) => true", "the frame of a shared link");
  check(again.index === 0 && again.quantity === "rotation" && again.zoom === info.zoom &&
        JSON.stringify(again.window_mm) === JSON.stringify(info.window_mm),
        `a shared link shows the same view (${page.url().split("#")[1]})`);
  await second.matches(again, "shared-link");
  second.done();
  await second.page.close();

  // The stress-strain panel, then back to the whole cell.
  await page.check("#panel");
  await page.click("#reset-view");
  info = await shown("(f) => f.panel && f.zoom === 1", "the panel");
  px = await pixelsOf("#frame");
  check(px.w > info.figure_width && px.w <= 1200, `the panel sits beside the frame (${info.figure_width} + ${px.w - info.figure_width} px)`);

  // Save figure (without the panel): the link gives a PNG of the chosen width.
  await page.screenshot({ path: path.join(scratch, "page.png") });
  await page.uncheck("#panel");
  await shown("(f) => !f.panel", "the frame without the panel");
  await page.fill("#figure-width", "900");
  await page.dispatchEvent("#figure-width", "change");
  const figure = await page.evaluate(async () => {
    const r = await fetch(document.getElementById("save-figure").href);
    const bytes = new Uint8Array(await r.arrayBuffer());
    const width = (bytes[16] << 24) | (bytes[17] << 16) | (bytes[18] << 8) | bytes[19];  // IHDR
    return { status: r.status, type: r.headers.get("Content-Type"), disposition: r.headers.get("Content-Disposition"), width };
  });
  check(figure.status === 200 && figure.type === "image/png" && /attachment/.test(figure.disposition) && figure.width === 900,
        `save figure downloads a PNG (${JSON.stringify(figure)})`);

  // Make movie: progress, then a link to the file.
  await page.fill("#movie-width", "400");
  await page.click("#make-movie");
  await page.waitForSelector("#movie-file:not([hidden])", { timeout: 60000 });
  const movie = await page.evaluate(async () => {
    const a = document.getElementById("movie-file");
    const r = await fetch(a.href);
    return { status: r.status, type: r.headers.get("Content-Type"), bytes: (await r.arrayBuffer()).byteLength,
             name: a.download, state: document.getElementById("movie-state").textContent };
  });
  check(movie.status === 200 && movie.type === "video/mp4" && movie.bytes > 1000 && /\.mp4$/.test(movie.name),
        `make movie offers the finished file (${JSON.stringify(movie)})`);
  done();
  } finally {
    const code = await server.stop();
    check(code === 0, `ovaldem view stopped cleanly on Ctrl-C (exit ${code})`);
  }
}

async function liveRun() {
  const out = path.join(scratch, "live");
  const server = await startServer(ovaldem, [liveCase, "--paused", "--overwrite", "--out", out]);
  try {
    const { page, shown, matches, done } = await openPage(server.base);
    await page.waitForFunction(() => /^paused/.test(document.getElementById("run-state").textContent));
    check(await page.textContent("#run-toggle") === "Run", "a run started with --paused waits for Run");
    await page.click("#run-toggle");
    await page.waitForFunction(() => /^done/.test(document.getElementById("run-state").textContent), null, { timeout: 120000 });
    const status = await page.evaluate(async () => (await fetch("/api/status")).json());
    const info = await shown(`(f) => f.index === ${status.frames - 1}`, "the last live frame");
    const seen = await page.evaluate(() => window.ovaldemView.framesShown);
    check(seen >= 3, `frames reached the page while the run went on (${seen} shown of ${status.frames})`);
    check(info.sheared && info.gamma > 0.009, `the page followed the run to its end (gamma ${info.gamma})`);
    await matches(info, "live-final", path.join(out, "final.state"), "tiny-shear");
    done();
  } finally {
    const code = await server.stop();
    check(code === 0, `ovaldem view of a live run stopped cleanly (exit ${code})`);
  }
}

try {
  await savedStates();
  await liveRun();
} catch (e) {
  check(false, e.message);
} finally {
  await browser.close();
}
console.log(failures ? `${failures} check(s) failed` : "all checks passed");
process.exit(failures ? 1 : 0);

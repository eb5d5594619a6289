// SPDX-License-Identifier: MIT
// The study page of `ovaldem view` in a real headless browser (Debian's
// chromium driven by playwright-core), over the tiny 4-point study run by
// the local executor from the page itself:
// - the page opens on a study not yet run: four points pending;
// - "Run the pending points here" starts `ovaldem sweep`; the statuses
//   change (running, then done) without a reload, and the figure gains the
//   points as they finish;
// - one point is made to fail (its states/ folder is taken by a file): the
//   page shows its error; the file removed, Retry on the page runs it again
//   to done;
// - a click on a point's dot in the figure opens that point, whose frame
//   equals, pixel for pixel, `ovaldem render` of its state with the frame's
//   options; a second point beside it follows it to the same shear strain.
//
//   node study.test.mjs OVALDEM STUDY.toml SCRATCH_DIR
import { execFileSync } from "node:child_process";
import { mkdirSync, readFileSync, readdirSync, rmSync, writeFileSync } from "node:fs";
import path from "node:path";
import { launchChromium, samePixels, shownFrame, startServer } from "./serve.mjs";

const [ovaldem, studyFile, scratch] = process.argv.slice(2);
if (!scratch) {
  console.error("usage: node study.test.mjs OVALDEM STUDY.toml SCRATCH_DIR");
  process.exit(2);
}
rmSync(scratch, { recursive: true, force: true });
const out = path.join(scratch, "out");
const failing = "flatness-0.7_seed-2";
// A file where the run's states/ folder goes: the point fails when it writes its first state.
mkdirSync(path.join(out, failing), { recursive: true });
writeFileSync(path.join(out, failing, "states"), "not a folder\n");

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) failures++;
}

const browser = await launchChromium();
const server = await startServer(ovaldem, [studyFile, "--out", out]);
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 950 }, deviceScaleFactor: 1 });
  const problems = [];
  page.on("pageerror", (e) => problems.push("page error: " + e.message));
  page.on("console", (m) => { if (m.type() === "error" && !/404/.test(m.text())) problems.push("console: " + m.text()); });
  page.on("request", (r) => { if (!r.url().startsWith(server.base) && !r.url().startsWith("blob:")) problems.push("external request: " + r.url()); });
  let loads = 0;
  page.on("load", () => loads++);
  const study = () => page.evaluate(() => window.ovaldemStudy.study);
  const waitFor = (predicate, what, timeout = 120000) =>
    page.waitForFunction(predicate, null, { timeout, polling: 100 }).catch(() => { throw new Error("the page never showed " + what); });
  const stateOnPage = (name) => page.locator(`tr[data-point="${name}"] td.state`).textContent();

  await page.goto(server.base);
  await waitFor(() => window.ovaldemStudy.study, "the study");
  let s = await study();
  check(s.points.length === 4 && s.counts.pending === 4, `four points, all pending (${JSON.stringify(s.counts)})`);
  const plotsBefore = await page.evaluate(() => window.ovaldemStudy.plotLoads);

  // Run them from the page; watch a point run, then all but one be done.
  await page.click("#run-pending");
  await waitFor(() => window.ovaldemStudy.study.points.some((p) => p.state === "running"), "a running point", 30000);
  check(true, "a point shows as running");
  await waitFor(() => { const c = window.ovaldemStudy.study.counts; return c.done === 3 && c.failed === 1; }, "three done, one failed");
  s = await study();
  const failed = s.points.find((p) => p.state === "failed");
  check(failed && failed.name === failing, `the point made to fail is the failed one (${failed && failed.name})`);
  const shownError = await page.locator(`tr[data-point="${failing}"] td.detail`).textContent();
  check(failed && failed.error.length > 10 && shownError.includes(failed.error),
        `the page shows its error line ("${shownError.trim()}")`);
  check(await stateOnPage("flatness-1_seed-1") === "done", "the table says done");
  await waitFor(() => window.ovaldemStudy.dots.length === 3, "the figure with three points");
  const plotsAfter = await page.evaluate(() => window.ovaldemStudy.plotLoads);
  check(plotsAfter > plotsBefore, `the figure was drawn again as points finished (${plotsBefore} -> ${plotsAfter} draws)`);
  await page.waitForFunction(() => !window.ovaldemStudy.study.actions.some((a) => a.state === "running"), null, { timeout: 30000 });
  s = await study();
  const sweep = s.actions.find((a) => a.what.startsWith("run the"));
  check(sweep && sweep.state === "failed" && sweep.exit_status === 1,
        `the sweep's outcome is on the page: ${sweep && sweep.state}, exit ${sweep && sweep.exit_status} (${sweep && sweep.message})`);
  await page.screenshot({ path: path.join(scratch, "study-failed.png") });

  // Retry from the page, the obstacle gone.
  rmSync(path.join(out, failing, "states"));
  await page.click(`tr[data-point="${failing}"] button.retry`);
  await waitFor(() => window.ovaldemStudy.study.counts.done === 4, "the retried point done");
  check(await stateOnPage(failing) === "done", "retry from the page ran the failed point to done");
  await page.waitForFunction(() => window.ovaldemStudy.study.actions.some((a) => a.what.startsWith("retry") && a.state !== "running"),
                             null, { timeout: 30000 });
  const retried = (await study()).actions.find((a) => a.what.startsWith("retry"));
  check(retried.state === "done" && retried.exit_status === 0 && !/error/.test(retried.message),
        `the retry's outcome is its own, not the first run's error (${retried.state}, exit ${retried.exit_status}: ${retried.message})`);
  await waitFor(() => window.ovaldemStudy.dots.length === 4, "the figure with four points");

  // A click on a dot opens its point.
  const dot = await page.evaluate(() => window.ovaldemStudy.dots.find((d) => d.point === "flatness-1_seed-2"));
  const img = await page.locator("#plot").boundingBox();
  const natural = await page.evaluate(() => ({ w: document.getElementById("plot").naturalWidth, h: document.getElementById("plot").naturalHeight }));
  await page.mouse.click(img.x + dot.x * img.width / natural.w, img.y + dot.y * img.height / natural.h);
  await waitFor(() => window.ovaldemStudy.open !== "", "an open point", 10000);
  const opened = await page.evaluate(() => window.ovaldemStudy.open);
  check(opened === "flatness-1_seed-2", `a click on the dot opened its point (${opened})`);
  const paneOf = async (name) => {
    for (let k = 0; k < 100; ++k) {
      const f = page.frames().find((fr) => fr.url().includes(`/point/${name}/`));
      if (f) return f;
      await new Promise((done) => setTimeout(done, 100));
    }
    throw new Error("no frame of " + name);
  };
  const shownIn = (frame, predicate, what) =>
    frame.waitForFunction(`(() => { const v = window.ovaldemView; return v && v.frame && !v.inflight && !v.dirty && (${predicate})(v.frame); })()`,
      null, { timeout: 30000 }).then(() => frame.evaluate(() => window.ovaldemView.frame))
      .catch(() => { throw new Error("the point's page never showed " + what); });
  const pane = await paneOf(opened);
  const info = await shownIn(pane, "(f) => true", "a frame");
  const states = readdirSync(path.join(out, opened, "states")).filter((f) => f.endsWith(".bin") || f.endsWith(".state")).sort();
  check(info.index === states.length - 1, `the point shows its last state (${info.index + 1} of ${states.length})`);

  // The frame against `ovaldem render` of the same state with its options:
  // the image, its info and its URL taken together from the pane.
  const shot = await shownFrame(pane);
  const q = new URL(shot.url, pane.url()).searchParams, png = path.join(scratch, "render.png");
  execFileSync(ovaldem, ["render", path.join(out, opened, "states", states[shot.info.index]), "-o", png,
                         "--width", String(shot.info.figure_width), "--color-by", q.get("color"), "--colormap", q.get("cmap")],
               { stdio: "ignore" });
  const r = await samePixels(pane, shot.png, "data:image/png;base64," + readFileSync(png).toString("base64"));
  check(r.sameSize && r.differ === 0, `the point's frame equals ovaldem render's (${JSON.stringify(r)})`);

  // A second point beside it, at the same shear strain as the first.
  await page.selectOption("#second", "flatness-0.7_seed-2");
  const other = await paneOf("flatness-0.7_seed-2");
  await shownIn(other, "(f) => true", "the second point's frame");
  await pane.$eval("#timeline", (el) => { el.value = 4; el.dispatchEvent(new Event("input")); });
  const first = await shownIn(pane, "(f) => f.index === 4", "frame 5 of the first point");
  const beside = await shownIn(other, `(f) => Math.abs(f.gamma - ${first.gamma}) < 0.003`, `the second point near gamma ${first.gamma}`);
  check(Math.abs(beside.gamma - first.gamma) < 0.003,
        `the second point follows to the same strain (${(100 * first.gamma).toFixed(2)}% and ${(100 * beside.gamma).toFixed(2)}%)`);
  await page.screenshot({ path: path.join(scratch, "study.png") });
  check(problems.length === 0 && loads === 1,
        `no reloads, page errors or external requests (loads ${loads})` + (problems.length ? ": " + problems.join("; ") : ""));
} catch (e) {
  check(false, e.message);
} finally {
  await browser.close();
  await server.stop();
}
console.log(failures ? `${failures} checks failed` : "all checks passed");
process.exit(failures ? 1 : 0);

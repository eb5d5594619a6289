// SPDX-License-Identifier: MIT
// `ovaldem view --host 0.0.0.0` in Debian's chromium: the address it prints
// (with its generated token) opens the page, which shows frames, drops the
// token from its address and keeps it only as an HttpOnly SameSite=Strict
// cookie that reloads use; a browser without the cookie gets 401.
//
//   node view_token.test.mjs OVALDEM STATES_DIR
import { spawn } from "node:child_process";
import { launchChromium } from "./serve.mjs";

const [ovaldem, statesDir] = process.argv.slice(2);
if (!statesDir) {
  console.error("usage: node view_token.test.mjs OVALDEM STATES_DIR");
  process.exit(2);
}
let failures = 0;
function check(ok, what) {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) failures++;
}

const server = spawn(ovaldem, ["view", statesDir, "--host", "0.0.0.0", "--port", "0"], { stdio: ["ignore", "pipe", "inherit"] });
const exited = new Promise((resolve) => server.on("exit", (c) => resolve(c)));
const [, port, token] = await new Promise((resolve, reject) => {
  let out = "";
  server.stdout.on("data", (d) => {
    out += d;
    const m = out.match(/at http:\/\/[^ ]+:(\d+)\/\?token=([0-9a-f]{64}) /);
    if (m) resolve(m);
  });
  exited.then((code) => reject(new Error(`ovaldem view exited (${code}) before serving: ${out}`)));
  setTimeout(() => reject(new Error("ovaldem view did not start within 20 s")), 20000);
});
const base = `http://127.0.0.1:${port}/`;  // the machine's name would do as well; this one needs no DNS

const browser = await launchChromium();
try {
  const context = await browser.newContext({ viewport: { width: 1000, height: 800 } });
  const page = await context.newPage();
  const problems = [];
  page.on("pageerror", (e) => problems.push("page error: " + e.message));
  page.on("console", (m) => { if (m.type() === "error") problems.push("console: " + m.text()); });
  const shown = () => page.waitForFunction(() => window.ovaldemView && window.ovaldemView.framesShown > 0, null, { timeout: 30000 })
    .then(() => true, () => false);

  await page.goto(`${base}?token=${token}`);
  check(await shown(), "the printed address shows a frame");
  check(!page.url().includes(token), `the token has left the address (${page.url().split("#")[0]})`);
  check(!(await page.evaluate(() => document.cookie)).includes(token), "no script can read the cookie");
  const cookie = (await context.cookies()).find((c) => c.name === `ovaldem_token_${port}`);
  check(cookie && cookie.value === token && cookie.httpOnly && cookie.sameSite === "Strict",
    `the cookie is HttpOnly and SameSite=Strict (${JSON.stringify(cookie && { ...cookie, value: "..." })})`);
  await page.reload();
  check(await shown(), "a reload, with the cookie alone, shows a frame");
  check(problems.length === 0, "no page or console errors" + (problems.length ? ": " + problems.join("; ") : ""));

  const stranger = await (await browser.newContext()).newPage();
  const refused = await stranger.goto(base);
  check(refused.status() === 401, `a browser without the cookie gets 401 (${refused.status()})`);
} finally {
  await browser.close();
  server.kill("SIGINT");
  check((await exited) === 0, "ovaldem view stopped cleanly on Ctrl-C");
}
console.log(failures ? `${failures} checks failed` : "all checks passed");
process.exit(failures ? 1 : 0);

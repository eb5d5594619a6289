// SPDX-License-Identifier: MIT
// Shared by the browser scripts: `ovaldem view` on a free port, and
// Debian's chromium as the issue asks (no bundled browser, no network).
import { spawn } from "node:child_process";
import { chromium } from "playwright-core";

// Starts `ovaldem view ARGS --port 0` and reads the address it serves at
// from its first line. stop() sends Ctrl-C and gives the exit status.
export async function startServer(ovaldem, args) {
  const server = spawn(ovaldem, ["view", ...args, "--port", "0"], { stdio: ["ignore", "pipe", "inherit"] });
  const exited = new Promise((resolve) => server.on("exit", (c) => resolve(c)));
  const base = await new Promise((resolve, reject) => {
    let out = "";
    server.stdout.on("data", (d) => {
      out += d;
      const m = out.match(/at (http:\/\/127\.0\.0\.1:\d+\/)/);
      if (m) resolve(m[1]);
    });
    exited.then((code) => reject(new Error(`ovaldem view exited (${code}) before serving: ${out}`)));
    setTimeout(() => reject(new Error("ovaldem view did not start within 20 s")), 20000);
  });
  return { base, stop: async () => { server.kill("SIGINT"); return exited; } };
}

// Debian's chromium; its version is printed, so that a failure names the browser.
export async function launchChromium() {
  const browser = await chromium.launch({
    executablePath: "/usr/bin/chromium",
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking"],
  });
  console.log(`browser: chromium ${browser.version()}`);
  return browser;
}

// The frame a viewer page (or a study's pane) shows, as one record: its
// info, the URL it was asked with and its pixels (a PNG data URL), all of
// the same image. A newer frame that replaces it meanwhile (a layout change
// asks for one at the pane's new size) is taken instead, whole.
export function shownFrame(frame) {
  return frame.evaluate(async () => {
    const v = window.ovaldemView, img = document.getElementById("frame");
    for (;;) {
      const info = v.frame, url = v.lastUrl, src = img.src;
      try {
        await img.decode();
      } catch {
        continue;  // replaced while decoding
      }
      if (img.src !== src || v.frame !== info) continue;
      const c = document.createElement("canvas");
      c.width = img.naturalWidth;
      c.height = img.naturalHeight;
      c.getContext("2d").drawImage(img, 0, 0);
      return { info, url, png: c.toDataURL("image/png") };
    }
  });
}

// Two PNG data URLs, decoded by the browser, pixel by pixel: sizes, pixels
// that differ and the largest difference of a channel.
export function samePixels(frame, a, b) {
  return frame.evaluate(async ([a, b]) => {
    const load = (src) => new Promise((ok, bad) => { const i = new Image(); i.onload = () => ok(i); i.onerror = bad; i.src = src; });
    const [x, y] = [await load(a), await load(b)];
    if (x.naturalWidth !== y.naturalWidth || x.naturalHeight !== y.naturalHeight)
      return { sameSize: false, size: [x.naturalWidth, x.naturalHeight, y.naturalWidth, y.naturalHeight] };
    const px = (im) => { const c = document.createElement("canvas"); c.width = im.naturalWidth; c.height = im.naturalHeight;
      const g = c.getContext("2d"); g.drawImage(im, 0, 0); return g.getImageData(0, 0, c.width, c.height).data; };
    const p = px(x), q = px(y);
    let differ = 0, max = 0;
    for (let i = 0; i < p.length; i += 4) {
      const d = Math.max(Math.abs(p[i] - q[i]), Math.abs(p[i + 1] - q[i + 1]), Math.abs(p[i + 2] - q[i + 2]));
      if (d > 0) differ++;
      if (d > max) max = d;
    }
    return { sameSize: true, differ, max, pixels: p.length / 4 };
  }, [a, b]);
}

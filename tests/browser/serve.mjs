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

export function launchChromium() {
  return chromium.launch({
    executablePath: "/usr/bin/chromium",
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking"],
  });
}

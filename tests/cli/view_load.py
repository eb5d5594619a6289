#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The viewer under load beside a live run (issue 18): how much the load slows
the solver, and what the server process holds meanwhile.

    view_load.py OVALDEM CASE.toml WORKDIR [--pairs N]

Runs `ovaldem view CASE --port 0` N times without and N times with load,
alternating (the order cancels a drift of the machine), each to the end of the
run, and compares the run's own wall times (summary.json: preparation and
shear, the same steps in every run). The load, on loopback: 20 pages asking 5
frames at once of the newest frame (1000x1000) again and again, 50 event
streams opened and dropped, 8 clients that never finish a request (renewed as
the server lets them go) and /api/status asked every 20 ms, whose latency is
reported. Of the server process: peak RSS (VmHWM) and its threads.

The pages would be on other machines; here they share the cores with the
run, so their threads go at nice 19 (--clients-nice), lest the clients' own
CPU be counted against the server (the poller, asking little, is not).
"""
import argparse
import http.client
import json
import os
import re
import socket
import statistics
import subprocess
import threading
import time


def get(port, path, timeout=30):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=timeout)
    try:
        c.request("GET", path)
        r = c.getresponse()
        return r.status, r.read()
    finally:
        c.close()


def threads_of(pid):
    return len(os.listdir(f"/proc/{pid}/task"))


def hwm_kb(pid):
    with open(f"/proc/{pid}/status") as f:
        return int(re.search(r"VmHWM:\s+(\d+)", f.read()).group(1))


class Load:
    def __init__(self, port, pid):
        self.port, self.pid, self.stop = port, pid, threading.Event()
        self.frames = [0] * 20
        self.superseded = self.failed = self.streams = 0
        self.status_ms, self.threads_peak = [], 0
        self.lock = threading.Lock()
        self.pages = [threading.Thread(target=self.page, args=(k,)) for k in range(20)]
        self.others = [threading.Thread(target=f) for f in (self.events, self.slow, self.poll)]

    def page(self, k):
        n = 0
        while not self.stop.is_set():
            status = json.loads(get(self.port, "/api/status")[1])
            if status["frames"] == 0:
                time.sleep(0.1)
                continue
            at_once = []
            for j in range(5):
                n += 1
                path = (f"/api/frame?index={status['frames'] - 1}&width=1000&height=1000"
                        f"&zoom={1 + 0.01 * (n % 100):.2f}&client=load-{k}")
                at_once.append(threading.Thread(target=self.frame, args=(k, path)))
            for t in at_once:
                t.start()
            for t in at_once:
                t.join()

    def frame(self, k, path):
        try:
            code, body = get(self.port, path)
        except OSError:
            code, body = 0, b""
        with self.lock:
            if code == 200:
                self.frames[k] += 1
            elif code == 409 and b"superseded" in body:
                self.superseded += 1
            else:
                self.failed += 1

    def events(self):
        while not self.stop.is_set() and self.streams < 50:
            s = socket.create_connection(("127.0.0.1", self.port))
            s.sendall(b"GET /api/events HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n")
            s.settimeout(5)
            try:
                s.recv(4096)
            except OSError:
                pass
            s.close()
            self.streams += 1
            time.sleep(0.2)

    def slow(self):
        while not self.stop.is_set():
            held = [socket.create_connection(("127.0.0.1", self.port)) for _ in range(8)]
            for s in held:
                s.sendall(b"GET /api/status HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: ")
            self.stop.wait(7.5)  # the server lets them go after 7 s
            for s in held:
                s.close()

    def poll(self):
        while not self.stop.is_set():
            t0 = time.monotonic()
            code, _ = get(self.port, "/api/status")
            self.status_ms.append(1e3 * (time.monotonic() - t0))
            if code != 200:
                self.failed += 1
            self.threads_peak = max(self.threads_peak, threads_of(self.pid))
            time.sleep(0.02)

    def start(self, nice):
        for t in self.pages:  # the others ask little, and the poller's own delays would count
            t.run = self.niced(t.run, nice)
        for t in self.pages + self.others:
            t.start()

    @staticmethod
    def niced(body, nice):
        def run():
            # This thread only, and those it starts (Linux).
            os.setpriority(os.PRIO_PROCESS, threading.get_native_id(), nice)
            body()
        return run

    def end(self):
        self.stop.set()
        for t in self.pages + self.others:
            t.join()


def run(ovaldem, case, out, loaded, nice):
    view = subprocess.Popen([ovaldem, "view", case, "--port", "0", "--out", out],
                            stdout=subprocess.PIPE, text=True)
    port = int(re.search(r"http://[^ ]+:(\d+)/", view.stdout.readline()).group(1))
    threads_start = threads_of(view.pid)
    load = Load(port, view.pid) if loaded else None
    if load:
        load.start(nice)
    while json.loads(get(port, "/api/status")[1])["run"]["state"] == "running":
        time.sleep(0.2)
    if load:
        load.end()
    time.sleep(4)  # the HTTP threads of the load end when idle
    figures = {"threads_start": threads_start, "threads_end": threads_of(view.pid), "hwm_kb": hwm_kb(view.pid)}
    view.send_signal(2)
    view.wait(30)
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    figures.update(prepare_s=summary["prepare_wall_s"], shear_s=summary["shear_wall_s"])
    if load:
        ms = sorted(load.status_ms)
        figures.update(frames=sum(load.frames), min_frames=min(load.frames), superseded=load.superseded,
                       failed=load.failed, streams=load.streams, status_p50=ms[len(ms) // 2],
                       status_p99=ms[-(-99 * len(ms) // 100) - 1], status_n=len(ms), threads_peak=load.threads_peak)
    return figures


def main():
    a = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    a.add_argument("ovaldem")
    a.add_argument("case")
    a.add_argument("work")
    a.add_argument("--pairs", type=int, default=2)
    a.add_argument("--clients-nice", type=int, default=19)
    args = a.parse_args()
    os.makedirs(args.work, exist_ok=True)
    results = {False: [], True: []}
    for k in range(args.pairs):
        for loaded in (False, True):
            r = run(os.path.abspath(args.ovaldem), os.path.abspath(args.case),
                    os.path.join(args.work, f"run-{k}-{'load' if loaded else 'idle'}"), loaded, args.clients_nice)
            results[loaded].append(r)
            print(("load: " if loaded else "idle: ") + json.dumps(r), flush=True)
    for stage in ("prepare_s", "shear_s"):
        idle = statistics.median(r[stage] for r in results[False])
        loaded = statistics.median(r[stage] for r in results[True])
        print(f"{stage}: median {idle:.2f} s idle, {loaded:.2f} s under load: x{loaded / idle:.3f}")


if __name__ == "__main__":
    main()

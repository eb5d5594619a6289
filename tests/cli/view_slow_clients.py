#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The viewer against slow and idle clients (issue 31; apps/view/guarded_server.hpp).

    view_slow_clients.py OVALDEM STATES_DIR WORKDIR [--seconds 30]

On loopback: 150 clients each send a request header one byte a second,
reconnecting when the viewer lets them go, for 30 s. Meanwhile a normal
client asks for the page, /api/status and a frame, again and again: every
answer must come, each within 1 s. No trickling connection may stay open
past the header deadline (5 s) by more than a second, and the server runs
no thread for a trickler (they wait in reception): fewer than 30 in all.

Off loopback (when this machine has an address other than loopback): at
most 32 connections from one address are let in; the 33rd and on are
refused at once with 503, while a loopback client is still answered.
"""
import argparse
import http.client
import os
import re
import socket
import subprocess
import threading
import time

HEADER_DEADLINE = 5.0  # GuardedServer::kRequestSeconds
PER_ADDRESS = 32       # GuardedServer::kMaxPerAddress


def start_viewer(ovaldem, states, work, *extra):
    log = open(os.path.join(work, f"view{len(extra)}.log"), "w+")
    proc = subprocess.Popen([ovaldem, "view", states, "--port", "0", "--out", os.path.join(work, "out"), *extra],
                            stdout=log, stderr=subprocess.STDOUT)
    for _ in range(100):
        log.seek(0)
        m = re.search(r" at http://[^ ]+:(\d+)/", log.read())
        if m:
            return proc, int(m.group(1))
        time.sleep(0.1)
    proc.kill()
    raise SystemExit("the viewer printed no address")


def timed_get(port, path, headers=None):
    t = time.monotonic()
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    try:
        c.request("GET", path, headers=headers or {})
        r = c.getresponse()
        r.read()
        return r.status, time.monotonic() - t
    finally:
        c.close()


class Tricklers:
    """n connections that send a header a byte a second, renewed when let go."""

    REQUEST = b"GET /api/status HTTP/1.1\r\nHost: 127.0.0.1\r\nUser-Agent: trickle\r\n\r\n"

    def __init__(self, port, n):
        self.port, self.n = port, n
        self.lifetimes, self.lock, self.stop = [], threading.Lock(), threading.Event()
        self.thread = threading.Thread(target=self.run)

    def connect(self):
        s = socket.create_connection(("127.0.0.1", self.port))
        s.setblocking(False)
        return [s, time.monotonic(), 0]

    def run(self):
        conns = [self.connect() for _ in range(self.n)]
        while not self.stop.wait(1.0):
            for k, c in enumerate(conns):
                s, born, sent = c
                gone = False
                try:
                    s.recv(4096)  # the viewer's 408, or its close: let go
                    gone = True
                except BlockingIOError:
                    pass
                except OSError:
                    gone = True
                if not gone:
                    try:
                        s.send(self.REQUEST[sent % (len(self.REQUEST) - 4):][:1])  # never the blank line
                        c[2] += 1
                    except OSError:
                        gone = True
                if gone:
                    with self.lock:
                        self.lifetimes.append(time.monotonic() - born)
                    s.close()
                    conns[k] = self.connect()
        now = time.monotonic()
        with self.lock:
            self.open_at_end = [now - c[1] for c in conns]
        for c in conns:
            c[0].close()


def threads_of(pid):
    return len(os.listdir(f"/proc/{pid}/task"))


def slow_clients_on_loopback(args):
    proc, port = start_viewer(args.ovaldem, args.states, args.work)
    try:
        trick = Tricklers(port, 150)
        trick.thread.start()
        time.sleep(1.5)  # all connected and trickling
        worst, answers, peak_threads = 0.0, 0, 0
        end = time.monotonic() + args.seconds
        while time.monotonic() < end:
            for path in ("/", "/api/status", "/api/frame?index=0&width=600&height=400"):
                status, seconds = timed_get(port, path)
                assert status == 200, (path, status)
                worst = max(worst, seconds)
                answers += 1
                assert seconds < 1.0, f"{path} took {seconds:.2f} s beside 150 trickling clients"
            peak_threads = max(peak_threads, threads_of(proc.pid))
            time.sleep(0.2)
        trick.stop.set()
        trick.thread.join()
        held = max(trick.lifetimes)
        assert len(trick.lifetimes) >= 150, f"only {len(trick.lifetimes)} trickling connections were let go"
        assert held < HEADER_DEADLINE + 1.5, f"a trickling connection stayed open {held:.1f} s"
        assert max(trick.open_at_end) < HEADER_DEADLINE + 1.5, "a trickling connection outlived the deadline"
        # The viewer's own (about 10) and those answering the normal client: none per trickler.
        assert peak_threads < 30, f"the viewer ran {peak_threads} threads beside 150 tricklers"
        print(f"loopback: {answers} answers beside 150 trickling clients, the slowest {1e3 * worst:.0f} ms; "
              f"{len(trick.lifetimes)} trickling connections let go after at most {held:.1f} s; "
              f"at most {peak_threads} threads")
    finally:
        proc.terminate()
        proc.wait(timeout=30)


def own_address():
    """An IPv4 address of this machine other than loopback, or None."""
    try:
        out = subprocess.run(["hostname", "-I"], capture_output=True, text=True, timeout=5).stdout.split()
    except OSError:
        return None
    return next((a for a in out if re.fullmatch(r"\d+\.\d+\.\d+\.\d+", a) and not a.startswith("127.")), None)


def per_address_limit(args):
    address = own_address()
    if address is None:
        print("off loopback: not checked (this machine has no address but loopback)")
        return
    token = "slow-clients-test-token"
    proc, port = start_viewer(args.ovaldem, args.states, args.work, "--host", "0.0.0.0", "--token", token)
    try:
        idle = []
        for _ in range(PER_ADDRESS + 8):
            s = socket.create_connection((address, port))
            s.settimeout(2.0)
            idle.append(s)
        time.sleep(0.5)
        refused = 0
        for s in idle:
            try:
                if s.recv(64).startswith(b"HTTP/1.1 503"):
                    refused += 1
            except socket.timeout:
                pass  # let in: waits for its header
        assert refused == 8, f"{refused} of {len(idle)} connections from {address} refused (limit {PER_ADDRESS})"
        status, seconds = timed_get(port, "/api/status", {"Authorization": f"token {token}"})
        assert status == 200 and seconds < 1.0, (status, seconds)
        print(f"off loopback: {PER_ADDRESS} connections from {address} let in, the next 8 refused with 503; "
              f"loopback answered in {1e3 * seconds:.0f} ms")
        for s in idle:
            s.close()
    finally:
        proc.terminate()
        proc.wait(timeout=30)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("ovaldem")
    p.add_argument("states")
    p.add_argument("work")
    p.add_argument("--seconds", type=float, default=30.0)
    args = p.parse_args()
    os.makedirs(args.work, exist_ok=True)
    slow_clients_on_loopback(args)
    per_address_limit(args)
    print("slow clients: all checks passed")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""tools/lossy_relay/lossy_relay.py against a fake server that, like rcssserver, answers each
client's init from a socket of its own:
  * mapping: two clients get their own downstream port, and what they send there reaches
    the server on their own server socket (never the other client's);
  * impairment: with --loss 0.3 --dup 0.1 --reorder 0.2 the shares seen on the far side
    match, and datagrams arrive out of order;
  * bounds: the relay stops by itself after --max-seconds and writes its counts.

    lossy_relay_test.py RELAY_SCRIPT
"""
import json
import os
import socket
import subprocess
import sys
import tempfile
import time

RELAY = sys.argv[1]


def free_port():
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def fail(msg):
    print(f"FAIL: {msg}")
    sys.exit(1)


class FakeServer:
    """Init port + one socket per client, echoing "(seen CLIENT_NO PAYLOAD)"."""

    def __init__(self):
        self.main = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.main.bind(("127.0.0.1", 0))
        self.main.setblocking(False)
        self.port = self.main.getsockname()[1]
        self.own = {}  # client address (as seen here) -> (number, socket)

    def poll(self, seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            busy = False
            try:
                data, addr = self.main.recvfrom(65536)
                busy = True
                if addr not in self.own:
                    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
                    s.bind(("127.0.0.1", 0))
                    s.setblocking(False)
                    self.own[addr] = (len(self.own) + 1, s)
                n, s = self.own[addr]
                s.sendto(b"(init l %d)" % n, addr)
            except BlockingIOError:
                pass
            for addr, (n, s) in list(self.own.items()):
                try:
                    data, frm = s.recvfrom(65536)
                    busy = True
                    if frm == addr:
                        s.sendto(b"(seen %d %s)" % (n, data), addr)
                except BlockingIOError:
                    pass
            if not busy:
                time.sleep(0.0005)


def start_relay(listen, server_port, *extra):
    stats = tempfile.mktemp(suffix=".json")
    p = subprocess.Popen([sys.executable, RELAY, "--listen-port", str(listen), "--server-port",
                          str(server_port), "--stats", stats, *extra])
    time.sleep(0.3)
    return p, stats


def client():
    c = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    c.bind(("127.0.0.1", 0))
    c.setblocking(False)
    return c


def drain(sock, server, seconds):
    got = []
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        server.poll(0.002)
        while True:
            try:
                got.append(sock.recvfrom(65536))
            except BlockingIOError:
                break
    return got


def test_mapping():
    server = FakeServer()
    listen = free_port()
    relay, stats = start_relay(listen, server.port, "--max-seconds", "20")
    try:
        a, b = client(), client()
        a.sendto(b"(init A)", ("127.0.0.1", listen))
        b.sendto(b"(init B)", ("127.0.0.1", listen))
        ra, rb = drain(a, server, 0.5), drain(b, server, 0.3)
        if len(ra) != 1 or len(rb) != 1:
            fail(f"each client should get one init reply: {ra} {rb}")
        (ma, pa), (mb, pb) = ra[0], rb[0]
        if {ma, mb} != {b"(init l 1)", b"(init l 2)"}:
            fail(f"init replies {ma} {mb}")
        if pa == pb or pa[1] == listen or pb[1] == listen:
            fail(f"the clients must get downstream ports of their own: {pa} {pb} (listen {listen})")
        a.sendto(b"(dash 1)", pa)
        b.sendto(b"(dash 2)", pb)
        ea, eb = drain(a, server, 0.5), drain(b, server, 0.3)
        want_a = b"(seen " + ma[8:9] + b" (dash 1))"
        want_b = b"(seen " + mb[8:9] + b" (dash 2))"
        if [m for m, _ in ea] != [want_a] or [m for m, _ in eb] != [want_b]:
            fail(f"commands must reach the client's own server socket: {ea} {eb}")
        if ea[0][1] != pa or eb[0][1] != pb:
            fail("the answers must come from the same downstream port")
        # A repeated init (to the listening port) goes to the server's init port again.
        a.sendto(b"(init A)", ("127.0.0.1", listen))
        again = drain(a, server, 0.5)
        if [m for m, _ in again] != [ma] or again[0][1] != pa:
            fail(f"a repeated init must be answered on the client's own port: {again}")
    finally:
        relay.terminate()
        relay.wait(5)
    print("PASS mapping: one socket pair per client, repeated init routed to the init port")


def test_impairment():
    server = FakeServer()
    listen = free_port()
    n = 3000
    relay, stats = start_relay(listen, server.port, "--loss", "0.3", "--dup", "0.1", "--reorder",
                               "0.2", "--reorder-min-ms", "2", "--reorder-max-ms", "10",
                               "--seed", "5", "--max-seconds", "8")
    try:
        c = client()
        own = None
        for _ in range(50):  # the init itself may be lost: retry, as a client does
            c.sendto(b"(init C)", ("127.0.0.1", listen))
            r = drain(c, server, 0.1)
            if r:
                own = r[0][1]
                break
        if own is None:
            fail("no init reply through the relay in 50 attempts at 30% loss")
        drain(c, server, 0.1)
        got = []
        for i in range(n):  # paced, so that no socket buffer overflows
            c.sendto(b"%d" % i, own)
            if i % 10 == 9:
                got += drain(c, server, 0.003)
        got += drain(c, server, 1.5)
        seq = [int(m.split()[2].rstrip(b")")) for m, _ in got if m.startswith(b"(seen")]
        # Both ways: each datagram survives with 0.7 * 0.7 (+ duplicates).
        share = len(set(seq)) / n
        if not 0.42 <= share <= 0.56:
            fail(f"{share:.3f} of the datagrams came back, expected about 0.49")
        if len(seq) <= len(set(seq)):
            fail("no duplicate arrived")
        inversions = sum(1 for x, y in zip(seq, seq[1:]) if y < x)
        if inversions < 20:
            fail(f"only {inversions} out-of-order arrivals")
    finally:
        t0 = time.monotonic()
        code = relay.wait(30)  # ends by itself at --max-seconds
        waited = time.monotonic() - t0
    s = json.load(open(stats))
    os.unlink(stats)
    if code != 0 or s["end"] != "max_seconds":
        fail(f"the relay should stop itself at --max-seconds: code {code}, {s}")
    up = s["to_server"]
    drop = up["dropped"] / up["received"]
    if not 0.26 <= drop <= 0.34:
        fail(f"dropped share to the server {drop:.3f}, expected 0.3: {s}")
    print(f"PASS impairment: {share:.3f} came back, {len(seq) - len(set(seq))} duplicates, "
          f"{inversions} inversions; relay stopped by itself ({waited:.1f} s after the traffic); {s}")


test_mapping()
test_impairment()

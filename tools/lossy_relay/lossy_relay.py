#!/usr/bin/env python3
"""A lossy UDP relay for tests: sits between clients and an rcssserver-compatible server on
loopback and drops, duplicates and reorders a given share of the datagrams, both ways.

    lossy_relay.py --listen-port 7000 --server-port 6000 --loss 0.1 [--dup 0.02]
                   [--reorder 0.05] [--seed 1] [--max-seconds 300] [--stats FILE]

The server answers each client from a port of its own (rcssserver's per-client socket after
the init), so the relay keeps one socket pair per client:
  * upstream: one socket per client address toward the server, so that the server sees one
    address per client and answers each on its own port;
  * downstream: the listening port answers what the server sends from its init port; what it
    sends from a client's own port goes out on a downstream socket of that client's own, so
    the client learns a port of its own exactly as it would from the server, and its later
    datagrams to that socket go on to the server's port for it.

Every loop is bounded in time (--max-seconds, --idle-seconds) and count (--max-datagrams,
--max-clients). SIGTERM / SIGINT end it; the counts go to --stats (JSON) and stderr.
"""
import argparse
import heapq
import json
import random
import selectors
import signal
import socket
import sys
import time

MAX_DATAGRAM = 65536


class Link:
    """One client: its address, its upstream socket and (once the server answered from the
    client's own port) its downstream socket and that server port."""

    def __init__(self, client_addr, up_sock):
        self.client_addr = client_addr
        self.up = up_sock
        self.down = None
        self.server_own = None


class Relay:
    def __init__(self, args):
        self.args = args
        self.rng = random.Random(args.seed)
        self.sel = selectors.DefaultSelector()
        self.server_main = (args.server_host, args.server_port)
        self.listen = self._socket(args.listen_port)
        self.sel.register(self.listen, selectors.EVENT_READ, ("listen", None))
        self.links = {}  # client address -> Link
        self.queue = []  # (due time, sequence, socket, payload, destination)
        self.seq = 0
        self.stop = False
        self.stats = {d: {"received": 0, "dropped": 0, "duplicated": 0, "delayed": 0, "sent": 0}
                      for d in ("to_server", "to_client")}
        self.stats["clients"] = 0
        self.stats["foreign"] = 0
        self.stats["end"] = ""

    def _socket(self, port):
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        s.bind((self.args.listen_host, port))
        s.setblocking(False)
        return s

    # ---- impairment ---------------------------------------------------------------------
    def forward(self, sock, payload, dest, direction):
        st = self.stats[direction]
        st["received"] += 1
        a = self.args
        if self.rng.random() < a.loss:
            st["dropped"] += 1
            return
        delay = 0.0
        if self.rng.random() < a.reorder:
            delay = self.rng.uniform(a.reorder_min_ms, a.reorder_max_ms) / 1000.0
            st["delayed"] += 1
        copies = 1
        if self.rng.random() < a.dup:
            copies = 2
            st["duplicated"] += 1
        now = time.monotonic()
        for i in range(copies):
            extra = 0.0 if i == 0 else self.rng.uniform(0.0, a.reorder_max_ms) / 1000.0
            if delay == 0.0 and extra == 0.0:
                self._send(sock, payload, dest, direction)
            else:
                self.seq += 1
                heapq.heappush(self.queue, (now + delay + extra, self.seq, sock, payload, dest,
                                            direction))

    def _send(self, sock, payload, dest, direction):
        try:
            sock.sendto(payload, dest)
            self.stats[direction]["sent"] += 1
        except OSError:
            pass  # e.g. the client has gone: a lost datagram like any other

    def flush_due(self, now):
        while self.queue and self.queue[0][0] <= now:
            _, _, sock, payload, dest, direction = heapq.heappop(self.queue)
            if sock.fileno() >= 0:
                self._send(sock, payload, dest, direction)

    # ---- routing ------------------------------------------------------------------------
    def link_for(self, client_addr):
        link = self.links.get(client_addr)
        if link is None:
            if len(self.links) >= self.args.max_clients:
                return None
            up = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            up.bind((self.args.listen_host, 0))
            up.setblocking(False)
            link = Link(client_addr, up)
            self.links[client_addr] = link
            self.sel.register(up, selectors.EVENT_READ, ("up", link))
            self.stats["clients"] += 1
        return link

    def on_readable(self, kind, link, sock):
        for _ in range(64):  # a bounded burst per socket, then the others get their turn
            try:
                payload, addr = sock.recvfrom(MAX_DATAGRAM)
            except (BlockingIOError, InterruptedError):
                return
            except OSError:
                return  # ICMP errors of an earlier send: nothing to read
            self.total += 1
            self.last_traffic = time.monotonic()
            if kind == "listen":
                # A client's first contact (or a repeated init): to the server's init port.
                target = self.link_for(addr)
                if target is not None:
                    self.forward(target.up, payload, self.server_main, "to_server")
            elif kind == "down":
                if addr != link.client_addr:
                    self.stats["foreign"] += 1
                    continue
                self.forward(link.up, payload, link.server_own or self.server_main, "to_server")
            else:  # "up": from the server
                if addr == self.server_main:
                    self.forward(self.listen, payload, link.client_addr, "to_client")
                    continue
                if link.down is None:
                    link.down = self._socket(0)
                    self.sel.register(link.down, selectors.EVENT_READ, ("down", link))
                link.server_own = addr
                self.forward(link.down, payload, link.client_addr, "to_client")

    def run(self):
        a = self.args
        start = time.monotonic()
        self.total = 0
        self.last_traffic = start
        while not self.stop:
            now = time.monotonic()
            if now - start > a.max_seconds:
                self.stats["end"] = "max_seconds"
                break
            if self.total >= a.max_datagrams:
                self.stats["end"] = "max_datagrams"
                break
            if self.total and now - self.last_traffic > a.idle_seconds:
                self.stats["end"] = "idle"
                break
            timeout = 0.05
            if self.queue:
                timeout = max(0.0, min(timeout, self.queue[0][0] - now))
            for key, _ in self.sel.select(timeout):
                kind, link = key.data
                self.on_readable(kind, link, key.fileobj)
            self.flush_due(time.monotonic())
        if not self.stats["end"]:
            self.stats["end"] = "signal"
        self.stats["seconds"] = round(time.monotonic() - start, 1)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--listen-host", default="127.0.0.1")
    p.add_argument("--listen-port", type=int, required=True, help="the port the clients use")
    p.add_argument("--server-host", default="127.0.0.1")
    p.add_argument("--server-port", type=int, required=True, help="the server's player port")
    p.add_argument("--loss", type=float, default=0.0, help="share of datagrams dropped, each way")
    p.add_argument("--dup", type=float, default=0.0, help="share sent twice")
    p.add_argument("--reorder", type=float, default=0.0,
                   help="share held back reorder-min-ms..reorder-max-ms (later ones overtake)")
    p.add_argument("--reorder-min-ms", type=float, default=5.0)
    p.add_argument("--reorder-max-ms", type=float, default=30.0)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--max-seconds", type=float, default=600.0, help="stop after this long")
    p.add_argument("--idle-seconds", type=float, default=30.0,
                   help="stop after this long without traffic (once there was some)")
    p.add_argument("--max-datagrams", type=int, default=10_000_000)
    p.add_argument("--max-clients", type=int, default=64)
    p.add_argument("--stats", help="write the counts here (JSON) at the end")
    args = p.parse_args(argv)
    for name in ("loss", "dup", "reorder"):
        v = getattr(args, name)
        if not 0.0 <= v <= 1.0:
            p.error(f"--{name} must be in [0, 1], not {v}")
    if not 0.0 <= args.reorder_min_ms <= args.reorder_max_ms:
        p.error("--reorder-min-ms must be in [0, --reorder-max-ms]")
    try:
        relay = Relay(args)
    except OSError as e:
        print(f"lossy_relay: cannot bind {args.listen_host}:{args.listen_port}: {e}",
              file=sys.stderr)
        return 2

    def on_signal(signum, frame):
        relay.stop = True

    signal.signal(signal.SIGTERM, on_signal)
    signal.signal(signal.SIGINT, on_signal)
    relay.run()
    text = json.dumps(relay.stats, sort_keys=True)
    print(f"lossy_relay: {text}", file=sys.stderr)
    if args.stats:
        with open(args.stats, "w") as f:
            f.write(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

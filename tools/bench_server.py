"""Benchmark: the physics server with many clients against a lesson without any.

    python tools/bench_server.py [--seconds 300] [--clients 50] [--json-clients 25]
                                 [--speed 1.0] [--lesson long-mixed]

Runs the same lesson three times in real time (10 ticks a second, so every client is fed
at 10 Hz): with no server, serving `--clients` clients on 127.0.0.1 (`--json-clients` of
them on the JSON stream, the rest on the paper's lines), and with no server again (the
baseline is the mean of the two runs without; their difference shows the noise). The
clients run in a second process with one asyncio loop, so their own work does not land on
the lesson's process.

Measured:
- the lesson's busy time per tick: wall time from the end of one pacing sleep to the start
  of the next, i.e. everything the loop does in a tick including its listeners (the pacer
  is wrapped for this); the goal is at most +10 % with the clients;
- the process CPU time per tick (lesson plus server thread);
- tick-to-client latency: from the call of `ServerListener.lesson_tick` to the client's
  read of that tick's line, both stamped with `time.monotonic()` (CLOCK_MONOTONIC, one
  clock for both processes on Linux), p50 and p99 over every client and tick;
- lines dropped, and whether the two lesson logs are the same bytes.

Prints Markdown for BENCHMARKS.md; `--json` prints the figures as JSON.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import citydrive.lesson.loop as loop_module
from citydrive.lesson.catalogue import find_lesson
from citydrive.lesson.control import LessonControl, Pacer
from citydrive.lesson.loop import run_lesson
from citydrive.server.listener import ServerListener

LOOPBACK = "127.0.0.1"
SETTLE_TICKS = 10
"""Ticks left out at the start (SUMO start-up lands on the first) [ticks]."""


class BusyPacer(Pacer):
    """A `Pacer` that keeps, for each tick, the wall time between two sleeps [s]."""

    last: BusyPacer | None = None

    def __init__(self, speed):
        super().__init__(speed)
        self.busy: list[float] = []
        self._awake_since = time.perf_counter()
        BusyPacer.last = self

    def restart(self, simulated: float) -> None:
        super().restart(simulated)
        self._awake_since = time.perf_counter()

    def wait_until(self, simulated: float, between=None) -> None:
        self.busy.append(time.perf_counter() - self._awake_since)
        super().wait_until(simulated, between)
        self._awake_since = time.perf_counter()


class StampedServer(ServerListener):
    """A `ServerListener` that notes when each tick was handed to it (monotonic [s]) and
    how long the hand-over took the lesson thread [s]."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.stamps: list[float] = []
        self.hand_over_time = 0.0

    def lesson_tick(self, tick) -> None:
        began = time.perf_counter()
        self.stamps.append(time.monotonic())
        super().lesson_tick(tick)
        self.hand_over_time += time.perf_counter() - began


def run_once(spec, speed: float, listeners=(), control=None) -> dict:
    """One lesson; its busy and CPU time per tick and its log's bytes."""
    with tempfile.TemporaryDirectory() as out:
        cpu = time.process_time()
        outcome = run_lesson(spec, Path(out), listeners=listeners, control=control, speed=speed)
        cpu = time.process_time() - cpu
        log = (Path(out) / "lesson.jsonl").read_bytes()
    busy = BusyPacer.last.busy[SETTLE_TICKS:]
    ordered = sorted(busy)
    return {
        "ticks": outcome.times.ticks,
        "busy_mean_ms": 1e3 * statistics.fmean(busy),
        "busy_p50_ms": 1e3 * ordered[len(ordered) // 2],
        "busy_p99_ms": 1e3 * ordered[int(0.99 * (len(ordered) - 1))],
        "cpu_per_tick_ms": 1e3 * cpu / max(outcome.times.ticks, 1),
        "log": log,
    }


def serve_clients(spec, speed: float, clients: int, json_clients: int, others=None) -> dict:
    """The lesson with a server and `clients` clients in a second process; with `others`,
    the server's threads and the clients run on those CPUs."""
    control = LessonControl()
    server = StampedServer(LOOPBACK, 0, control=control, cpus=others)
    port = server.start()[1]
    with tempfile.TemporaryDirectory() as out:
        received = Path(out) / "received.json"
        where = "-" if others is None else ",".join(str(cpu) for cpu in sorted(others))
        roles = [str(port), str(clients), str(json_clients), str(received), where]
        child = subprocess.Popen([sys.executable, __file__, "--client-process", *roles])
        deadline = time.monotonic() + 30.0
        while _streaming(server) < clients:
            if time.monotonic() > deadline or child.poll() is not None:
                raise RuntimeError("the client process did not connect")
            time.sleep(0.05)
        result = run_once(spec, speed, [server], control)
        stats = server.stats()
        child.wait(60.0)
        arrivals = json.loads(received.read_text())
    latencies = sorted(
        arrived - server.stamps[index]
        for client in arrivals
        for index, arrived in enumerate(client)
        if index < len(server.stamps)
    )
    result.update(
        latency_p50_ms=1e3 * latencies[len(latencies) // 2],
        latency_p99_ms=1e3 * latencies[int(0.99 * (len(latencies) - 1))],
        latency_max_ms=1e3 * latencies[-1],
        lines_received=sum(len(client) for client in arrivals),
        hand_over_us=1e6 * server.hand_over_time / max(len(server.stamps), 1),
        dropped=stats["dropped"],
        hand_over_dropped=stats["hand_over_dropped"],
    )
    return result


def _streaming(server: ServerListener) -> int:
    return sum(1 for c in server.stats()["per_client"] if c["format"] is not None)


async def _client(port: int, greeting: bytes, arrivals: list[float]) -> None:
    reader, writer = await asyncio.open_connection(LOOPBACK, port)
    writer.write(greeting)
    await writer.drain()
    while True:
        line = await reader.readline()
        if not line:
            break
        now = time.monotonic()
        if line.startswith(b"{"):
            kind = json.loads(line).get("type")
            if kind == "end":
                break
            if kind != "tick":
                continue
        arrivals.append(now)
    writer.close()


async def _clients(port: int, clients: int, json_clients: int) -> list[list[float]]:
    arrivals: list[list[float]] = [[] for _ in range(clients)]
    await asyncio.gather(
        *(
            _client(port, b"JSON\n" if i < json_clients else b"PAPER\n", arrivals[i])
            for i in range(clients)
        )
    )
    return arrivals


def client_process(port: int, clients: int, json_clients: int, out: Path, cpus: str) -> None:
    """The clients' side: read every stream to its end, keep each tick's arrival time."""
    if cpus != "-":
        os.sched_setaffinity(0, {int(cpu) for cpu in cpus.split(",")})
    arrivals = asyncio.run(_clients(port, clients, json_clients))
    out.write_text(json.dumps(arrivals))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lesson", default="long-mixed")
    parser.add_argument("--seconds", type=float, default=300.0, help="simulated lesson [s]")
    parser.add_argument("--speed", type=float, default=1.0, help="real-time factor")
    parser.add_argument("--clients", type=int, default=50)
    parser.add_argument("--json-clients", type=int, default=25, help="of them on JSON lines")
    parser.add_argument(
        "--pin",
        action="store_true",
        help="lesson thread on CPU 0, server threads and clients on the other CPUs",
    )
    parser.add_argument("--json", action="store_true", help="print JSON for machines")
    parser.add_argument("--client-process", nargs=5, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.client_process:
        port, clients, json_clients, out, cpus = args.client_process
        client_process(int(port), int(clients), int(json_clients), Path(out), cpus)
        return 0
    loop_module.Pacer = BusyPacer
    others = None
    if args.pin:
        cpus = sorted(os.sched_getaffinity(0))
        if len(cpus) < 2:
            parser.error("--pin needs at least two CPUs")
        os.sched_setaffinity(0, {cpus[0]})  # this (the lesson's) thread only
        others = set(cpus[1:])
    spec = find_lesson(args.lesson).with_overrides(duration=args.seconds)
    run_lesson(spec.with_overrides(duration=2.0), Path(tempfile.mkdtemp()))  # warm caches
    before = run_once(spec, args.speed)
    served = serve_clients(spec, args.speed, args.clients, args.json_clients, others)
    after = run_once(spec, args.speed)
    same_log = before.pop("log") == served.pop("log") == after.pop("log")
    alone = {key: 0.5 * (before[key] + after[key]) for key in before}
    spread = abs(before["busy_mean_ms"] - after["busy_mean_ms"]) / alone["busy_mean_ms"]
    figures = {
        "lesson": spec.name,
        "seconds": args.seconds,
        "speed": args.speed,
        "clients": args.clients,
        "json_clients": args.json_clients,
        "pinned": args.pin,
        "no_clients": alone,
        "no_clients_before": before,
        "no_clients_after": after,
        "no_clients_spread_pct": 100.0 * spread,
        "with_clients": served,
        "busy_increase_pct": 100.0 * (served["busy_mean_ms"] / alone["busy_mean_ms"] - 1.0),
        "same_log": same_log,
    }
    if args.json:
        print(json.dumps(figures, indent=2))
        return 0
    print(
        f"lesson '{spec.name}', {args.seconds:.0f} s simulated at {args.speed:g}x real time; "
        f"{args.clients} clients ({args.json_clients} JSON, "
        f"{args.clients - args.json_clients} paper) on {LOOPBACK}"
        + ("; lesson thread on CPU 0, server and clients on the others" if args.pin else "")
        + "\n"
    )
    print("| run | busy ms/tick mean | p50 | p99 | CPU ms/tick |")
    print("|---|---|---|---|---|")
    runs = (
        ("no clients, before", before),
        (f"{args.clients} clients", served),
        ("no clients, after", after),
    )
    for name, run in runs:
        print(
            f"| {name} | {run['busy_mean_ms']:.3f} | {run['busy_p50_ms']:.3f} | "
            f"{run['busy_p99_ms']:.3f} | {run['cpu_per_tick_ms']:.3f} |"
        )
    print(
        f"\nbusy time per tick with the clients against the mean of the runs without: "
        f"**{figures['busy_increase_pct']:+.1f} %** (goal <= +10 %); the two runs without "
        f"clients differ by {figures['no_clients_spread_pct']:.1f} %"
    )
    print(f"hand-over in ServerListener.lesson_tick: {served['hand_over_us']:.1f} us per tick")
    print(
        f"tick-to-client latency: p50 {served['latency_p50_ms']:.2f} ms, "
        f"p99 {served['latency_p99_ms']:.2f} ms, max {served['latency_max_ms']:.2f} ms "
        f"over {served['lines_received']} lines"
    )
    print(
        f"lines dropped: {served['dropped']}, lesson events dropped on the hand-over: "
        f"{served['hand_over_dropped']}; same lesson log with and without clients: {same_log}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())

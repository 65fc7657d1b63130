"""`ServerListener`: a lesson listener that streams the lesson over TCP.

The server runs an asyncio event loop in a background thread. The lesson thread never
waits for it: each listener call appends to a bounded hand-over queue and, if the server
thread is not already due to look, releases a lock that a small waker thread waits on; the
waker passes the nudge on to the loop with ``call_soon_threadsafe``. The waker is there for
the GIL: writing to the loop's wake-up socket from the lesson thread would release the GIL
in mid-tick and let the server thread encode and send before the tick is over; releasing a
lock keeps it (and, unlike setting an `Event`, never waits for the Event's own lock, which
a descheduled waker may hold), so the server's work runs while the lesson sleeps. Ticks
are encoded on the server thread, once per format in use.
"""

from __future__ import annotations

import asyncio
import contextlib
import ipaddress
import logging
import os
import threading
from collections import deque
from collections.abc import Callable, Collection
from typing import Any

from citydrive.server.hub import Hub
from citydrive.server.origin import start_pose
from citydrive.server.session import CLOSE_GRACE, ClientSession

LOG = logging.getLogger(__name__)
DEFAULT_HOST = "127.0.0.1"
QUEUE_LINES = 256
"""Per-client backlog while its socket is backed up [lines]."""
SEND_BUFFER = 64 * 1024
"""Kernel send buffer asked for each client socket [bytes]."""
WRITE_BUFFER = 16 * 1024
"""Event-loop buffer per client above which ticks go to the backlog [bytes]."""
MAX_CLIENTS = 128
"""Clients served at once."""
HAND_OVER = 4096
"""Lesson events waiting for the server thread before the oldest is dropped."""
START_TIMEOUT = 10.0
"""Longest wait for the server thread to bind [s]."""


def is_loopback(host: str) -> bool:
    """True for `localhost` and loopback addresses (127.0.0.0/8, ::1)."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def lesson_summary(info: Any, origin: tuple[float, float, float]) -> dict[str, Any]:
    """What the hello says about the lesson: enough for a remote view to load the same
    network and car (`network` is the server's path of the .net.xml; `car` what
    `load_car` takes), and the start pose `origin` the paper's lines count from."""
    spec, car = info.spec, info.car
    x, y, heading = origin
    network = getattr(spec, "network", None)
    return {
        "name": getattr(spec, "name", None),
        "car": getattr(spec, "car", None),
        "car_name": getattr(car, "name", None),
        "car_length": getattr(car, "length", None),
        "car_width": getattr(car, "width", None),
        "engine": getattr(spec, "engine", None),
        "gearbox": getattr(spec, "gearbox", None),
        "profile": getattr(spec, "profile", None),
        "seed": getattr(spec, "seed", None),
        "network": None if network is None else str(network),
        "route": list(info.route),
        "origin": {"x": round(x, 3), "y": round(y, 3), "heading": round(heading, 5)},
    }


def _usable_cpus() -> set[int]:
    return set(range(os.cpu_count() or 1))


class ServerListener:
    """Streams a lesson to TCP clients and passes their messages and commands back.

    Args:
        host: address to bind; loopback by default. Any other address needs `token`.
        port: TCP port; 0 picks a free one (see `address`).
        token: shared secret clients must present (``TOKEN <token>`` as the first line or
            ``"token"`` in the JSON hello); None on loopback lets local clients in freely.
        control: the lesson's `LessonControl`, if known before the lesson starts (so
            clients connected early can already send); otherwise taken from `LessonInfo`.
        queue_lines: per-client backlog of ticks while its socket is backed up [lines].
        send_buffer: kernel send buffer per client socket [bytes]; 0 keeps the system's.
        max_clients: clients served at once; one more gets a fatal error.
        cpus: CPUs the server's threads may run on (Linux), say all but the lesson's, so
            that serving does not evict the lesson's data from its core's caches.

    Use as a listener of `run_lesson`; it starts serving on `start()` or at the latest
    when the lesson starts, and shuts down when the lesson ends (or on `stop()`). On Linux
    its two threads run as SCHED_BATCH (see `_settle_thread`).
    """

    def __init__(
        self,
        host: str = DEFAULT_HOST,
        port: int = 0,
        token: str | None = None,
        *,
        control: Any = None,
        queue_lines: int = QUEUE_LINES,
        send_buffer: int = SEND_BUFFER,
        max_clients: int = MAX_CLIENTS,
        cpus: Collection[int] | None = None,
    ):
        if token is not None and (not token or any(c.isspace() for c in token)):
            raise ValueError("token: expected a non-empty string without blanks")
        if token is None and not is_loopback(host):
            raise ValueError(
                f"refusing to serve on {host} without a token: give one (--token) or bind "
                f"to {DEFAULT_HOST}"
            )
        if cpus is not None and not (cpus and set(cpus) <= _usable_cpus()):
            raise ValueError(f"cpus: expected some of {sorted(_usable_cpus())}, got {cpus}")
        if queue_lines < 1:
            raise ValueError(f"queue_lines: expected >= 1, got {queue_lines}")
        self.host, self.port = host, port
        self.cpus = None if cpus is None else set(cpus)
        self._hub = Hub(token, control, queue_lines, send_buffer, WRITE_BUFFER, max_clients)
        self._inbox: deque[tuple[Callable[..., None], tuple]] = deque(maxlen=HAND_OVER)
        self._wake_pending = False
        self._nudge = threading.Lock()
        """Held while there is nothing to pass on; the lesson thread releases it (a plain
        lock, not an Event: releasing never waits for another lock nor the GIL)."""
        self._nudge.acquire()
        self._waker_stop = False
        self._handed_over = 0
        self._hand_over_dropped = 0
        self._loop: asyncio.AbstractEventLoop | None = None
        self._thread: threading.Thread | None = None
        self._ready = threading.Event()
        self._start_error: BaseException | None = None
        self._stop_requested: asyncio.Future | None = None
        self._final_stats: dict[str, Any] | None = None
        self._paused_by: tuple[str, ...] = ()
        self._paused_at = 0.0

    # Life cycle

    def start(self) -> tuple[str, int]:
        """Bind and serve in the background; returns (host, port). Safe to call twice."""
        if self._thread is None:
            self._thread = threading.Thread(target=self._run, name="citydrive-server", daemon=True)
            self._thread.start()
            if not self._ready.wait(START_TIMEOUT):
                raise OSError(f"the server did not start within {START_TIMEOUT:.0f} s")
        if self._start_error is not None:
            raise self._start_error
        return self.address

    @property
    def address(self) -> tuple[str, int]:
        """(host, port) served; the port is the bound one once started."""
        return self.host, self.port

    @property
    def running(self) -> bool:
        """True while the server thread serves."""
        return self._thread is not None and self._thread.is_alive() and self._ready.is_set()

    def stop(self, reason: str = "the server stopped", timeout: float = 5.0) -> None:
        """End every client's stream with `reason`, close and join the thread."""
        self._shut_down(reason, None, None, timeout)

    def _shut_down(
        self,
        reason: str,
        t: float | None,
        completed: bool | None,
        timeout: float,
        verdict: dict[str, Any] | None = None,
        lesson_dir: str | None = None,
    ):
        thread = self._thread
        if thread is None or self._loop is None or not thread.is_alive():
            return
        self._hand_over(self._hub.end, reason, t, completed, verdict, lesson_dir)
        self._hand_over(self._request_stop)
        thread.join(timeout)

    def __enter__(self) -> ServerListener:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()

    # LessonListener

    def lesson_started(self, info: Any) -> None:
        self.start()
        pose = start_pose(info)
        self._hand_over(self._hub.started, lesson_summary(info, pose), pose[:2], info.control)

    def lesson_tick(self, tick: Any) -> None:
        if self._paused_by:
            self._paused_by = ()
            self._hand_over(self._hub.paused, self._paused_at, ())
        self._hand_over(self._hub.publish, tick)

    def lesson_paused(self, t: float, paused_by: tuple[str, ...]) -> None:
        if paused_by != self._paused_by:
            self._paused_by, self._paused_at = tuple(paused_by), t
            self._hand_over(self._hub.paused, t, self._paused_by)

    def lesson_ended(self, outcome: Any) -> None:
        verdict = getattr(outcome, "verdict", None)
        out_dir = getattr(outcome, "out_dir", None)
        self._shut_down(
            getattr(outcome, "reason", None) or "the lesson ended",
            getattr(outcome, "simulated_seconds", None),
            getattr(outcome, "completed", None),
            timeout=5.0,
            verdict=None if verdict is None else verdict.to_dict(),
            lesson_dir=None if out_dir is None else str(out_dir),
        )

    # Statistics

    def stats(self) -> dict[str, Any]:
        """Counters: clients, ticks, messages, bad lines, lines sent and dropped (in total
        and per client), lesson events dropped on the way to the server thread, and while
        serving "tasks": the tasks on the server's loop (1: the server itself)."""
        loop = self._loop
        if self.running and loop is not None:
            try:
                stats = asyncio.run_coroutine_threadsafe(self._stats(), loop).result(5.0)
            except (RuntimeError, TimeoutError):
                stats = self._final_stats or {}
        else:
            stats = dict(self._final_stats or self._hub.stats())
        return {
            **stats,
            "handed_over": self._handed_over,
            "hand_over_dropped": self._hand_over_dropped,
        }

    async def _stats(self) -> dict[str, Any]:
        return {**self._hub.stats(), "tasks": len(asyncio.all_tasks()) - 1}

    # The lesson thread's side of the hand-over

    def _hand_over(self, function: Callable[..., None], *args: Any) -> None:
        loop = self._loop
        if loop is None:
            return
        if len(self._inbox) == self._inbox.maxlen:
            self._hand_over_dropped += 1
        self._inbox.append((function, args))
        self._handed_over += 1
        if not self._wake_pending:
            # Exactly one release per wake-up: the flag stays set until the drain the
            # waker schedules, by which time the waker holds the lock again.
            self._wake_pending = True
            with contextlib.suppress(RuntimeError):  # released already by the shutdown
                self._nudge.release()

    # The waker thread

    def _pass_nudges_on(self) -> None:
        self._settle_thread()
        while True:
            self._nudge.acquire()
            loop = self._loop
            if self._waker_stop or loop is None:
                return
            try:
                loop.call_soon_threadsafe(self._drain)
            except RuntimeError:  # the loop has closed: nobody to tell
                return

    # The server thread

    def _drain(self) -> None:
        # Cleared before popping: an event appended meanwhile either is popped below or
        # schedules its own drain.
        self._wake_pending = False
        while self._inbox:
            function, args = self._inbox.popleft()
            try:
                function(*args)
            except Exception:  # one bad event must not stop the stream
                LOG.exception("the server could not handle %s", getattr(function, "__name__", ""))

    def _request_stop(self) -> None:
        if self._stop_requested is not None and not self._stop_requested.done():
            self._stop_requested.set_result(None)

    def _settle_thread(self) -> None:
        """Make the calling server thread a polite neighbour of the lesson thread (Linux;
        both calls act on this thread only). SCHED_BATCH keeps its fair share of the CPU but
        never preempts a running thread when it wakes, so the lesson thread that woke it
        finishes its tick first even when the CPUs are busy."""
        if self.cpus is not None and hasattr(os, "sched_setaffinity"):
            os.sched_setaffinity(0, self.cpus)
        if hasattr(os, "SCHED_BATCH"):
            with contextlib.suppress(OSError):  # refused by a sandbox: stay as we are
                os.sched_setscheduler(0, os.SCHED_BATCH, os.sched_param(0))

    def _run(self) -> None:
        self._settle_thread()
        loop = asyncio.new_event_loop()
        try:
            loop.run_until_complete(self._serve(loop))
        except BaseException as error:  # reported to start() or lost with the thread
            self._start_error = self._start_error or error
            self._ready.set()
        finally:
            self._final_stats = self._hub.stats()
            loop.close()

    async def _serve(self, loop: asyncio.AbstractEventLoop) -> None:
        self._stop_requested = loop.create_future()
        server = await loop.create_server(
            lambda: ClientSession(self._hub), self.host, self.port, reuse_address=True
        )
        self.port = server.sockets[0].getsockname()[1]
        self._loop = loop
        waker = threading.Thread(
            target=self._pass_nudges_on, name="citydrive-server-waker", daemon=True
        )
        waker.start()
        self._ready.set()
        try:
            await self._stop_requested
        finally:
            self._waker_stop = True
            with contextlib.suppress(RuntimeError):  # already released: the waker will see it
                self._nudge.release()
            waker.join(1.0)
            server.close()
            self._drain()
            self._hub.end(self._hub.ended or "the server stopped", self._hub.last_t, None)
            await _wait_for(lambda: not self._hub.sessions, CLOSE_GRACE + 0.2)
            self._hub.abort_all()
            await _wait_for(lambda: not self._hub.sessions, 0.5)
            await server.wait_closed()
            self._final_stats = self._hub.stats()
            self._loop = None


async def _wait_for(condition: Callable[[], bool], timeout: float) -> None:
    loop = asyncio.get_running_loop()
    deadline = loop.time() + timeout
    while not condition() and loop.time() < deadline:
        await asyncio.sleep(0.01)

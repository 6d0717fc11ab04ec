"""Who may hold one of the supervisor's connection slots, and who is closed to make room.

A connection is *unauthenticated* until one of its requests carrying the right token
has been answered; then it is *authenticated* and is never evicted. The caps:

- `total` connections of any kind (it bounds file descriptors);
- `unauthenticated` of them not yet authenticated, overall;
- `per_peer` unauthenticated ones from any one peer address.

When a newcomer would break a cap, the OLDEST *evictable* unauthenticated connection
(of that peer, or overall) is closed at once, never the newcomer. Evictable means
*idle*: the kernel holds no unread bytes for it (its first frame has not arrived; the
server answers a frame in the same callback that reads it, so an arrived frame never
waits in user space). Under the two unauthenticated caps a victim must also be older
than the grace period (`grace_s`); if there is none, the newcomer is admitted over those
caps for now, and the excess is closed once past the grace (`trim`). Only at the `total` cap
are idle ones of any age closed, oldest first; only if none is idle is the newcomer
refused. Besides, the server drops any connection that has not authenticated within
its deadline (ServerConfig.auth_deadline_s).

Why a robot with the token is served through a flood of idle connections, even one from
its own address. Take a connection C whose client writes its first frame within `grace_s`
of connecting, as SupervisorClient does (it writes right after connect):
1. While C's frame has not arrived, C is younger than `grace_s`, so the unauthenticated
   caps never pick it.
2. Once its bytes are in the kernel C is not idle, so no cap picks it; the loop turn that
   reads them answers the frame, and from then on C is authenticated: never evicted.
3. The `total` cap picks idle connections of any age, oldest first, so it reaches C only
   after closing every idle unauthenticated connection accepted before C; with the pool
   full that is about `total` minus the authenticated ones, all to be closed and replaced
   while C's frame is still on its way. (A flood reopening each closed connection at once,
   about 4,000 a second on loopback, keeps the pool at the cap; robots connecting afresh
   through it were all answered: see `eli bench supervisor`.)
4. C is refused outright only if `total` is filled by authenticated connections and ones
   whose bytes are being read: the first need the token, the second are answered or
   refused within a loop turn.
5. The deadline bounds how long a flood holds slots: an address holds at most `per_peer`
   connections older than `grace_s`, each for at most `auth_deadline_s`.
A storm of connects faster than the service can accept fills the kernel's listen queue
before any of this runs; that is a matter of CPU and of the firewall's rate limits.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

SCAN_LIMIT = 64  # victims are looked for among this many oldest; non-idle ones are transient


class Guest(Protocol):
    """A connection as admission sees it."""

    @property
    def peer(self) -> str: ...

    def is_idle(self) -> bool:
        """True when nothing the peer sent is waiting to be read."""
        ...

    def drop(self) -> None:
        """Close the connection (admission has already forgotten it)."""
        ...


@dataclass(frozen=True)
class Caps:
    """How many connections may be open, of which how many unauthenticated (overall and per peer)."""

    total: int
    unauthenticated: int
    per_peer: int
    grace_s: float


@dataclass(frozen=True)
class SlotCounts:
    """Connections holding slots right now."""

    authenticated: int
    unauthenticated: int


class Admission:
    """The slots of one server: admit, authenticate and release connections, evicting as the caps say."""

    def __init__(self, caps: Caps, clock: Callable[[], float]) -> None:
        self.caps = caps
        self._clock = clock
        self._authenticated: set[Guest] = set()
        self._waiting: OrderedDict[Guest, float] = OrderedDict()  # unauthenticated, oldest first -> since
        self._waiting_by_peer: dict[str, OrderedDict[Guest, float]] = {}

    def counts(self) -> SlotCounts:
        return SlotCounts(len(self._authenticated), len(self._waiting))

    def admit(self, guest: Guest) -> bool:
        """Give a newcomer an unauthenticated slot, closing others as needed; False: refuse it."""
        now = self._clock()
        peer_waiting = self._waiting_by_peer.get(guest.peer)
        while peer_waiting and len(peer_waiting) >= self.caps.per_peer and self._evict(peer_waiting, now, False):
            pass
        while len(self._waiting) >= self.caps.unauthenticated and self._evict(self._waiting, now, False):
            pass
        while len(self._authenticated) + len(self._waiting) >= self.caps.total:
            if not self._evict(self._waiting, now, True):
                return False
        self._waiting[guest] = now
        self._waiting_by_peer.setdefault(guest.peer, OrderedDict())[guest] = now
        return True

    def over_caps(self, peer: str) -> bool:
        """Whether this peer, or everyone together, holds more unauthenticated slots than allowed."""
        return len(self._waiting_by_peer.get(peer, ())) > self.caps.per_peer or len(self._waiting) > self.caps.unauthenticated

    def trim(self) -> bool:
        """Close the excess over the unauthenticated caps (old enough idle ones, oldest first);
        True while some excess remains (too young or busy: call again later)."""
        now = self._clock()
        for peer_waiting in list(self._waiting_by_peer.values()):
            while len(peer_waiting) > self.caps.per_peer and self._evict(peer_waiting, now, False):
                pass
        while len(self._waiting) > self.caps.unauthenticated and self._evict(self._waiting, now, False):
            pass
        return len(self._waiting) > self.caps.unauthenticated or any(
            len(q) > self.caps.per_peer for q in self._waiting_by_peer.values())

    def authenticate(self, guest: Guest) -> None:
        """The guest's request with the right token was answered: it keeps its slot for good."""
        if guest in self._waiting:
            self._forget_waiting(guest)
            self._authenticated.add(guest)

    def release(self, guest: Guest) -> None:
        """The connection ended (any reason); safe to call twice."""
        self._authenticated.discard(guest)
        if guest in self._waiting:
            self._forget_waiting(guest)

    def _forget_waiting(self, guest: Guest) -> None:
        del self._waiting[guest]
        peer_waiting = self._waiting_by_peer[guest.peer]
        del peer_waiting[guest]
        if not peer_waiting:
            del self._waiting_by_peer[guest.peer]

    def _evict(self, queue: OrderedDict[Guest, float], now: float, any_age: bool) -> bool:
        """Close the oldest idle guest of the queue (older than the grace unless any_age); False if none."""
        for scanned, (guest, since) in enumerate(queue.items()):
            if scanned >= SCAN_LIMIT or (not any_age and now - since < self.caps.grace_s):
                return False  # the queue is oldest first: the rest are younger still
            if guest.is_idle():
                self._forget_waiting(guest)
                guest.drop()
                return True
        return False

"""The robot's side of the supervisor: a synchronous socket client that never raises.

Each call sends one framed request and waits for its answer within the timeout;
anything else (unreachable, timeout, refusal, garbage) becomes an "unavailable"
verdict or a False ack, and the connection is dropped and re-opened on the next call.
"""

from __future__ import annotations

import itertools
import select
import socket
import threading
from datetime import datetime

from eli_kg.supervisor.protocol import (
    MAX_FRAME_BYTES,
    MAX_HEADER_BYTES,
    DoseAck,
    DoseRecord,
    ItemAnswer,
    ItemQuery,
    Message,
    Proposal,
    ProtocolError,
    Refusal,
    Verdict,
    decode,
    encode,
    parse_header,
)


class _Unavailable(Exception):
    def __init__(self, reason: str) -> None:
        super().__init__(reason)
        self.reason = reason


class SupervisorClient:
    """One robot's connection to a supervisor; safe to share between threads."""

    def __init__(self, host: str, port: int, token: str, timeout_s: float = 1.0) -> None:
        self.host = host
        self.port = port
        self.token = token
        self.timeout_s = timeout_s
        self._sock: socket.socket | None = None
        self._buffer = b""
        self._ids = itertools.count(1)
        self._lock = threading.Lock()

    def _connect(self) -> socket.socket:
        if self._sock is not None and not self._buffer:
            # poll, not select: select cannot watch a descriptor numbered 1024 or more
            poller = select.poll()
            poller.register(self._sock, select.POLLIN | select.POLLHUP | select.POLLERR)
            if poller.poll(0):  # an idle connection is readable only when the peer closed it
                self._drop()
        if self._sock is None:
            try:
                sock = socket.create_connection((self.host, self.port), timeout=self.timeout_s)
            except OSError as err:
                raise _Unavailable("unreachable") from err
            sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            self._sock, self._buffer = sock, b""
        return self._sock

    def _read_until(self, sock: socket.socket, predicate_len: int | None) -> bytes:
        while True:
            if predicate_len is None:
                cut = self._buffer.find(b"\n")
                if cut >= 0:
                    line, self._buffer = self._buffer[: cut + 1], self._buffer[cut + 1:]
                    return line
                if len(self._buffer) > MAX_HEADER_BYTES:
                    raise _Unavailable("protocol")
            elif len(self._buffer) >= predicate_len:
                body, self._buffer = self._buffer[:predicate_len], self._buffer[predicate_len:]
                return body
            try:
                chunk = sock.recv(65536)
            except socket.timeout as err:
                raise _Unavailable("timeout") from err
            except OSError as err:
                raise _Unavailable("unreachable") from err
            if not chunk:
                raise _Unavailable("unreachable")
            self._buffer += chunk

    def _call(self, message: Message, idempotent: bool = True) -> Message:
        with self._lock:
            request_id = str(next(self._ids))
            try:
                frame = encode(message, request_id, self.token)
            except ProtocolError as err:
                raise _Unavailable(err.reason) from err
            for attempt in (1, 2):
                fresh = self._sock is None
                sock = self._connect()
                try:
                    sock.settimeout(self.timeout_s)
                    sock.sendall(frame)
                    header = self._read_until(sock, None)
                    body = self._read_until(sock, parse_header(header, MAX_FRAME_BYTES))
                    envelope = decode(body)
                except _Unavailable as err:
                    self._drop()
                    if err.reason == "unreachable" and not fresh and attempt == 1 and idempotent:
                        continue  # a stale connection from before a restart: reconnect once
                    raise
                except (ProtocolError, OSError) as err:
                    self._drop()
                    raise _Unavailable("protocol" if isinstance(err, ProtocolError) else "unreachable") from err
                if isinstance(envelope.message, Refusal):
                    self._drop()
                    raise _Unavailable(envelope.message.reason)
                if envelope.request_id != request_id:
                    self._drop()
                    raise _Unavailable("protocol")
                return envelope.message
            raise _Unavailable("unreachable")

    def _drop(self) -> None:
        if self._sock is not None:
            try:
                self._sock.close()
            finally:
                self._sock, self._buffer = None, b""

    def vet(self, proposal: Proposal) -> Verdict:
        """The supervisor's verdict; Verdict(kind="unavailable", reason=...) if it cannot answer."""
        try:
            reply = self._call(proposal)
        except _Unavailable as err:
            return Verdict(kind="unavailable", reason=err.reason)
        if not isinstance(reply, Verdict) or reply.kind == "unavailable":
            return Verdict(kind="unavailable", reason="protocol")
        return reply

    def record_dose(self, patient: str, drug: str, time: datetime, robot: str, item_kind: str | None = None) -> bool:
        """True only once the supervisor has appended and fsync'ed the dose."""
        try:
            reply = self._call(DoseRecord(patient=patient, drug=drug, time=time, robot=robot, item_kind=item_kind),
                               idempotent=False)
        except _Unavailable:
            return False
        return isinstance(reply, DoseAck) and reply.recorded

    def is_medication(self, item: str) -> bool | None:
        """Whether the taxonomy calls this name a medication; None when it cannot be asked."""
        try:
            reply = self._call(ItemQuery(item=item))
        except _Unavailable:
            return None
        return reply.is_medication if isinstance(reply, ItemAnswer) else None

    def close(self) -> None:
        with self._lock:
            self._drop()

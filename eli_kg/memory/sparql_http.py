"""The SPARQL 1.1 Protocol, client side: one query or one update per HTTP request.

Requests are form POSTs (`query=` / `update=`), the one way every server takes (Oxigraph's
`oxigraph serve`, Virtuoso). The connection to each endpoint is kept open between requests,
so a turn's dozen requests do not each pay a TCP handshake; a kept connection the server
closed meanwhile is opened again once, before anything was answered.
"""

from __future__ import annotations

import http.client
import socket
from dataclasses import dataclass
from urllib.parse import urlencode, urlsplit

from eli_kg.memory.errors import MemoryInputError, StoreUnreachable

TIMEOUT_SECONDS = 30.0  # a server that accepted the request but never answers
RESULTS_TYPES = "application/sparql-results+json, application/sparql-results+xml;q=0.8"  # SELECT, ASK
GRAPH_TYPES = "application/n-triples, text/turtle;q=0.8, application/rdf+xml;q=0.5"  # CONSTRUCT, DESCRIBE
_STALE = (http.client.RemoteDisconnected, BrokenPipeError, ConnectionResetError, http.client.CannotSendRequest)


@dataclass(frozen=True)
class Reply:
    """What the server answered: its media type (without parameters) and the body."""

    media_type: str
    body: bytes


def check_endpoint_url(url: str, setting: str) -> None:
    """An endpoint is http(s)://HOST[:PORT]/PATH; anything else is refused, naming the setting."""
    parts = urlsplit(url)
    try:
        port_ok = parts.port is None or 0 < parts.port < 65536
    except ValueError:
        port_ok = False
    if parts.scheme not in ("http", "https") or not parts.hostname or not port_ok or parts.fragment:
        raise MemoryInputError(f"memory setting {setting!r}: a SPARQL endpoint is sparql:http://HOST/PATH "
                               f"(and ,http://HOST/PATH for a separate update endpoint), not {url!r}")


class Endpoint:
    """One endpoint URL, with its own kept-open connection."""

    def __init__(self, url: str) -> None:
        self.url = url
        parts = urlsplit(url)
        self._secure = parts.scheme == "https"
        self._host = parts.hostname or ""
        self._port = parts.port
        self._path = (parts.path or "/") + (f"?{parts.query}" if parts.query else "")
        self._connection: http.client.HTTPConnection | None = None

    def _connect(self) -> http.client.HTTPConnection:
        kind = http.client.HTTPSConnection if self._secure else http.client.HTTPConnection
        return kind(self._host, self._port, timeout=TIMEOUT_SECONDS)

    def post(self, field: str, text: str, accept: str = RESULTS_TYPES) -> Reply:
        """POST `field=text` (field 'query' or 'update'); StoreUnreachable if the server cannot be
        reached, MemoryInputError (with the server's reason) if it refuses the request."""
        body = urlencode({field: text}).encode("utf-8")
        headers = {"Content-Type": "application/x-www-form-urlencoded", "Accept": accept}
        for attempt in (1, 2):
            reused = self._connection is not None
            connection = self._connection or self._connect()
            self._connection = connection
            try:
                connection.request("POST", self._path, body, headers)
                response = connection.getresponse()
                data = response.read()
            except _STALE as err:
                self.close()
                if reused and attempt == 1:
                    continue  # the server closed the idle connection: open a fresh one, once
                reason = str(err) or type(err).__name__
                raise StoreUnreachable(f"cannot reach the SPARQL endpoint {self.url}: {reason}", self.url, reason) from None
            except (OSError, socket.timeout, http.client.HTTPException) as err:
                self.close()
                reason = getattr(err, "strerror", None) or str(err) or type(err).__name__
                raise StoreUnreachable(f"cannot reach the SPARQL endpoint {self.url}: {reason}", self.url,
                                       reason) from None
            if response.will_close:
                self.close()
            if response.status >= 300:
                said = " ".join(data.decode("utf-8", "replace").split())[:200]
                raise MemoryInputError(f"SPARQL endpoint {self.url} refused the {field}: HTTP {response.status} "
                                       f"{response.reason}{': ' + said if said else ''}")
            media_type = (response.getheader("Content-Type") or "").split(";")[0].strip().lower()
            return Reply(media_type, data)
        raise AssertionError("unreachable: the loop returns or raises")

    def close(self) -> None:
        if self._connection is not None:
            self._connection.close()
            self._connection = None

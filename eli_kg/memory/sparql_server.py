"""A small SPARQL 1.1 Protocol server over a pyoxigraph store, on the stdlib http.server.

It lets the `sparql:URL` store be tested (and tried) without installing a triple store
server: query and update at one URL, by GET, form POST or direct POST, as the protocol says.
The default graph of a query is the union of all graphs, as on Virtuoso.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from urllib.parse import parse_qs, urlparse

import pyoxigraph as ox

_RESULT_TYPES = (
    ("application/sparql-results+json", ox.QueryResultsFormat.JSON),
    ("application/sparql-results+xml", ox.QueryResultsFormat.XML),
)
_GRAPH_TYPES = (
    ("application/n-triples", ox.RdfFormat.N_TRIPLES),
    ("text/turtle", ox.RdfFormat.TURTLE),
    ("application/rdf+xml", ox.RdfFormat.RDF_XML),
)


def _pick(accept: str, table: tuple) -> tuple[str, object]:
    for mime, fmt in table:
        if mime in accept:
            return mime, fmt
    return table[-1]


class _Handler(BaseHTTPRequestHandler):
    store: ox.Store  # set on the subclass made per server

    def log_message(self, format: str, *args: object) -> None:  # noqa: A002 - quiet in tests
        return

    def _reply(self, status: int, mime: str, body: bytes) -> None:
        self.send_response(status)
        self.send_header("Content-Type", mime)
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)

    def do_GET(self) -> None:  # noqa: N802 - http.server's naming
        params = parse_qs(urlparse(self.path).query)
        if "query" not in params:
            self._reply(400, "text/plain", b"a GET request needs a query parameter")
            return
        self._query(params["query"][0], params)

    def do_POST(self) -> None:  # noqa: N802
        length = int(self.headers.get("Content-Length") or 0)
        body = self.rfile.read(length).decode("utf-8")
        kind = (self.headers.get("Content-Type") or "").split(";")[0].strip()
        params = parse_qs(urlparse(self.path).query)
        if kind == "application/sparql-query":
            self._query(body, params)
        elif kind == "application/sparql-update":
            self._update(body)
        elif kind == "application/x-www-form-urlencoded":
            form = parse_qs(body)
            if "query" in form:
                self._query(form["query"][0], {**params, **form})
            elif "update" in form:
                self._update(form["update"][0])
            else:
                self._reply(400, "text/plain", b"the form needs a query or an update")
        else:
            self._reply(415, "text/plain", f"unsupported content type {kind!r}".encode())

    def _query(self, text: str, params: dict[str, list[str]]) -> None:
        """Run a query; default-graph-uri and named-graph-uri parameters pick the dataset."""
        accept = self.headers.get("Accept") or ""
        dataset: dict[str, object] = {"use_default_graph_as_union": True}
        if params.get("default-graph-uri"):
            dataset = {"default_graph": [ox.NamedNode(u) for u in params["default-graph-uri"]]}
        if params.get("named-graph-uri"):
            dataset["named_graphs"] = [ox.NamedNode(u) for u in params["named-graph-uri"]]
        try:
            result = self.store.query(text, **dataset)
            if isinstance(result, (ox.QueryBoolean, ox.QuerySolutions)):
                mime, fmt = _pick(accept, _RESULT_TYPES)
                body = result.serialize(format=fmt)
            else:
                mime, fmt = _pick(accept, _GRAPH_TYPES)
                body = ox.serialize(list(result), format=fmt)
        except SyntaxError as err:
            self._reply(400, "text/plain", str(err).encode())
            return
        self._reply(200, mime, body or b"")

    def _update(self, text: str) -> None:
        try:
            self.store.update(text)
        except SyntaxError as err:
            self._reply(400, "text/plain", str(err).encode())
            return
        self._reply(204, "text/plain", b"")


@dataclass
class SparqlServer:
    """A running server; `url` is its endpoint. Stop it with `close()` (or use `with`)."""

    server: ThreadingHTTPServer
    thread: threading.Thread

    @property
    def url(self) -> str:
        host, port = self.server.server_address[:2]
        return f"http://{host}:{port}/sparql"

    def close(self) -> None:
        self.server.shutdown()
        self.server.server_close()
        self.thread.join()

    def __enter__(self) -> "SparqlServer":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def serve(store: ox.Store | None = None, host: str = "127.0.0.1", port: int = 0) -> SparqlServer:
    """Serve a store (a fresh in-RAM one by default) on host:port (0: any free port), in a thread."""
    handler = type("Handler", (_Handler,), {"store": store if store is not None else ox.Store()})
    server = ThreadingHTTPServer((host, port), handler)
    thread = threading.Thread(target=server.serve_forever, kwargs={"poll_interval": 0.02},
                              name="sparql-server", daemon=True)
    thread.start()
    return SparqlServer(server, thread)

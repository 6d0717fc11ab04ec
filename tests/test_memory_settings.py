"""One setting picks the store: a folder, `memory:`, or `sparql:URL`; nonsense is refused."""

import pytest

from eli_kg.memory import MemoryInputError, StoreSetting, default_folder, parse_setting


@pytest.mark.parametrize("text, expected", [
    ("memory:", StoreSetting("memory")),
    ("memory", StoreSetting("memory")),
    ("sparql:http://127.0.0.1:8890/sparql", StoreSetting("sparql", "http://127.0.0.1:8890/sparql")),
    ("/var/lib/eli", StoreSetting("folder", "/var/lib/eli")),
    ("  ./robot-memory ", StoreSetting("folder", "robot-memory")),
])
def test_a_setting_names_the_kind_of_store_and_where_it_is(text, expected):
    assert parse_setting(text) == expected


def test_no_setting_means_eli_memory_or_else_the_default_folder(monkeypatch):
    monkeypatch.delenv("ELI_MEMORY", raising=False)
    assert parse_setting(None) == StoreSetting("folder", str(default_folder()))
    monkeypatch.setenv("ELI_MEMORY", "memory:")
    assert parse_setting(None) == StoreSetting("memory")


@pytest.mark.parametrize("text", ["sparql:", "sparql:localhost:8890", "sparql:file:///etc/passwd"])
def test_a_sparql_setting_without_an_http_url_is_refused(text):
    with pytest.raises(MemoryInputError, match="sparql:http://HOST/PATH"):
        parse_setting(text)


def test_an_unreachable_endpoint_is_a_plain_error_not_a_traceback():
    import socket

    from eli_kg.memory import Memory

    with socket.socket() as probe:  # a port that was free a moment ago: nobody listens there
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    with pytest.raises(MemoryInputError, match=f"SPARQL endpoint http://127.0.0.1:{port}/sparql"):
        Memory.open(f"sparql:http://127.0.0.1:{port}/sparql")

"""One setting picks the store: a folder, `memory:`, or `sparql:QUERY_URL[,UPDATE_URL]`; nonsense
is refused; a robot id names this robot's own graphs."""

import pytest

from eli_kg.memory import MemoryInputError, StoreSetting, default_folder, parse_setting


@pytest.mark.parametrize("text, expected", [
    ("memory:", StoreSetting("memory")),
    ("memory", StoreSetting("memory")),
    ("sparql:http://127.0.0.1:8890/sparql", StoreSetting("sparql", "http://127.0.0.1:8890/sparql")),
    ("sparql:http://h:7878/query,http://h:7878/update", StoreSetting("sparql", "http://h:7878/query", "http://h:7878/update")),
    ("sparql: https://h/sparql , https://h/sparql ", StoreSetting("sparql", "https://h/sparql")),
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


@pytest.mark.parametrize("text", ["sparql:", "sparql:localhost:8890", "sparql:file:///etc/passwd",
                                  "sparql:http://h/query,", "sparql:http://h/query,ftp://h/update",
                                  "sparql:http://h/a,http://h/b,http://h/c", "sparql:http://h:99999/query",
                                  "sparql:http:///query"])
def test_a_sparql_setting_without_http_urls_is_refused(text):
    with pytest.raises(MemoryInputError, match="sparql:http://HOST/PATH"):
        parse_setting(text)


@pytest.mark.parametrize("name", ["", "two words", "-lead", "a/b", "x" * 64, "ünï"])
def test_a_robot_name_that_cannot_name_a_graph_is_refused(name, monkeypatch):
    from eli_kg.memory.settings import robot_id

    monkeypatch.setenv("ELI_ROBOT", "from-env")
    if name == "":
        assert robot_id(name) == "from-env"  # nothing said: $ELI_ROBOT
        return
    with pytest.raises(MemoryInputError, match="robot name"):
        robot_id(name)


def test_the_robot_id_is_eli_robot_or_else_the_host_name(monkeypatch):
    import socket

    from eli_kg.memory.settings import robot_id

    monkeypatch.delenv("ELI_ROBOT", raising=False)
    assert robot_id(None) == socket.gethostname().split(".")[0]
    monkeypatch.setenv("ELI_ROBOT", "room-12")
    assert robot_id(None) == "room-12" and robot_id("room-3") == "room-3"


def test_an_unreachable_endpoint_is_a_plain_error_not_a_traceback():
    import socket

    from eli_kg.memory import Memory

    with socket.socket() as probe:  # a port that was free a moment ago: nobody listens there
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    with pytest.raises(MemoryInputError, match=f"cannot reach the SPARQL endpoint http://127.0.0.1:{port}/sparql"):
        Memory.open(f"sparql:http://127.0.0.1:{port}/sparql")

"""`eli chat` on bad input: text that is not UTF-8, rules or grammar broken at start, a broken
ontology edit. One line names the file and line; memory is as it was; no traceback."""

from __future__ import annotations

from pathlib import Path

import pytest

from bad_input_support import copy_home, run_eli, stored_quads

LEFT = "Eli, what color is the object on the left?"


def chat(tmp_path: Path, *args: str, stdin: bytes = b"", home: Path | None = None):
    result = run_eli("chat", "--memory", str(tmp_path / "store"), "--lifelog", str(tmp_path / "lifelog"), *args,
                     data=tmp_path / "data", stdin=stdin, home=home)
    assert b"Traceback" not in result.stderr, result.stderr.decode()
    return result.returncode, result.stdout.decode(), result.stderr.decode()


@pytest.fixture
def started(tmp_path):
    """A store that one chat has used, and what it holds after a chat that says nothing
    (a new chat forgets the last one's conversation, so the comparison starts there)."""
    status, out, _err = chat(tmp_path, stdin=f"{LEFT}\n".encode())
    assert status == 0 and "ELI: It's blue." in out
    assert chat(tmp_path)[0] == 0
    return stored_quads(tmp_path / "store")


def test_a_script_that_is_not_utf8_is_refused_with_its_line_and_changes_nothing(tmp_path, started):
    script = tmp_path / "demo.txt"
    script.write_bytes(f"{LEFT}\n# a comment\nEli, grab the caf\xe9 cup.\n".encode("latin-1"))
    status, out, err = chat(tmp_path, "--script", str(script))
    assert status == 2 and out == ""
    assert err.strip().splitlines()[-1] == f"eli chat: {script}:3: not UTF-8 text (byte 0xe9 at column 18)"
    assert stored_quads(tmp_path / "store") == started


def test_a_piped_line_that_is_not_utf8_is_skipped_with_a_message(tmp_path, started):
    status, out, err = chat(tmp_path, stdin=b"Eli, grab the caf\xe9 cup.\n")
    assert status == 0
    assert "eli chat: standard input:1: not UTF-8 text (byte 0xe9 at column 18); line skipped" in err
    assert "You:" not in out
    assert stored_quads(tmp_path / "store") == started
    status, out, err = chat(tmp_path, stdin=b"\xff\n" + f"{LEFT}\n".encode())
    assert "standard input:1:" in err and "ELI: It's blue." in out


def test_rules_broken_at_start_run_on_their_last_good_copy(tmp_path):
    home = copy_home(tmp_path / "home")
    assert chat(tmp_path, stdin=f"{LEFT}\n".encode(), home=home)[0] == 0  # copies kept
    rules = home / "rules" / "reference.lp"
    lines = rules.read_text().splitlines()
    rules.write_text("\n".join(lines + ["position(O,left) :- base(O."]) + "\n")
    status, out, err = chat(tmp_path, stdin=f"{LEFT}\n".encode(), home=home)
    assert status == 0 and "ELI: It's blue." in out
    copy = tmp_path / "data" / "last_good" / "rules" / "reference.lp"
    assert f"eli chat: warning: {rules}:{len(lines) + 1}: " in err and f"using the last good copy {copy}" in err


def test_grammar_broken_at_start_without_a_copy_stops_with_status_2(tmp_path):
    home = copy_home(tmp_path / "home")
    grammar = home / "grammar" / "commands.grammar"
    lines = grammar.read_text().splitlines()
    grammar.write_text("\n".join(lines + ["=[broken"]) + "\n")
    status, out, err = chat(tmp_path, stdin=f"{LEFT}\n".encode(), home=home)
    assert status == 2 and out == ""
    assert err.strip().splitlines()[-1].startswith(f"eli chat: {grammar}:{len(lines) + 1}: bad rule header")
    assert "no last good copy" in err


def test_an_unsafe_rule_at_start_without_a_copy_stops_with_status_2(tmp_path):
    home = copy_home(tmp_path / "home")
    rules = home / "rules" / "decide.lp"
    lines = rules.read_text().splitlines()
    rules.write_text("\n".join(lines + ["unsafe(X) :- not seen(X)."]) + "\n")
    status, _out, err = chat(tmp_path, stdin=f"{LEFT}\n".encode(), home=home)
    assert status == 2
    assert f"eli chat: {rules}:{len(lines) + 1}: unsafe variables" in err


def test_a_broken_ontology_file_at_start_is_named_with_its_line(tmp_path, started):
    home = copy_home(tmp_path / "home")
    turtle = home / "ontology" / "eli.ttl"
    lines = turtle.read_text().splitlines()
    turtle.write_text("\n".join(lines + ["eli:Broken a ."]) + "\n")
    status, out, err = chat(tmp_path, stdin=f"{LEFT}\n".encode(), home=home)
    assert status == 0 and "ELI: It's blue." in out
    assert f"eli chat: warning: {turtle}:{len(lines) + 1}:" in err and "keeping its previous triples" in err

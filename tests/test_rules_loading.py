"""Rules and grammar are checked when they load: a broken file at start falls back to the
last good copy (with a warning naming file and line), or stops ELI cleanly when there is
none; a rule that cannot be ground, or a decide.lp that decides nothing, is refused."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from eli_kg.language import Grammar
from eli_kg.language.grammar import GrammarError
from eli_kg.last_good import LastGoodCopies
from eli_kg.paths import GRAMMAR_DIR, RULES_DIR
from eli_kg.reasoning import DecisionKind, Reasoner, RuleBook, RulesError
from eli_kg.reasoning.facts import FactBase
from eli_kg.reasoning.rulebook import CHECK_SCENE, DIALOG_RULES
from eli_kg.supervisor.rules import SupervisorRules

UNSAFE = "unsafe(X) :- not seen(X).\n"


@pytest.fixture
def rules(tmp_path: Path) -> Path:
    folder = tmp_path / "rules"
    folder.mkdir()
    for name in DIALOG_RULES:
        shutil.copy(RULES_DIR / name, folder / name)
    return folder


def append(path: Path, text: str) -> int:
    """Append lines to a file; the number of the first appended line."""
    before = path.read_text()
    path.write_text(before + text)
    return len(before.splitlines()) + 1


def test_the_shipped_rules_act_on_the_test_scene():
    facts = tuple(line for line in CHECK_SCENE.read_text().splitlines() if line and not line.startswith("%"))
    decision = Reasoner(RuleBook()).decide(FactBase(facts, {"o1": "blue", "o2": "white"}))
    assert decision.kind is DecisionKind.ACT and decision.target == "blue"


def test_a_rule_that_cannot_be_ground_is_refused_at_start_with_file_and_line(rules):
    line = append(rules / "reference.lp", UNSAFE)
    with pytest.raises(RulesError) as err:
        RuleBook(rules)
    assert err.value.path == rules / "reference.lp" and err.value.line == line
    assert "unsafe" in str(err.value) and f"reference.lp:{line}:" in str(err.value)


def test_an_emptied_decide_lp_is_refused_at_start(rules):
    (rules / "decide.lp").write_text("% nothing here any more\n")
    with pytest.raises(RulesError) as err:
        RuleBook(rules)
    assert err.value.path == rules / "decide.lp" and "decide nothing" in str(err.value)


@pytest.mark.parametrize("edit", ["unsafe", "emptied"])
def test_an_edit_that_cannot_decide_is_refused_on_reload_and_the_old_rules_decide(rules, edit):
    book = RuleBook(rules)
    good = book.program
    if edit == "unsafe":
        line = append(rules / "decide.lp", UNSAFE)
    else:
        (rules / "decide.lp").write_text("")
        line = None
    errors = book.reload()
    assert [(e.path, e.line) for e in errors] == [(rules / "decide.lp", line)]
    assert book.program == good


def test_a_broken_file_at_start_uses_its_last_good_copy_and_says_so(rules, tmp_path):
    copies = LastGoodCopies(tmp_path / "copies")
    good = RuleBook(rules, copies=copies).program  # a run that loaded: copies kept
    line = append(rules / "reference.lp", "position(O,left) :- base(O.\n")
    book = RuleBook(rules, copies=copies)
    assert book.program == good
    assert len(book.start_warnings) == 1
    warning = book.start_warnings[0]
    assert f"{rules / 'reference.lp'}:{line}:" in warning and str(copies.path_of("reference.lp")) in warning
    assert copies.read("reference.lp") == (RULES_DIR / "reference.lp").read_text()  # the copy is not overwritten


def test_a_broken_file_at_start_without_a_copy_says_there_is_none(rules, tmp_path):
    line = append(rules / "reference.lp", "position(O,left) :- base(O.\n")
    with pytest.raises(RulesError) as err:
        RuleBook(rules, copies=LastGoodCopies(tmp_path / "none"))
    assert err.value.line == line and "no last good copy" in str(err.value)


def test_a_broken_grammar_file_at_start_uses_its_last_good_copy(tmp_path):
    folder = tmp_path / "grammar"
    shutil.copytree(GRAMMAR_DIR, folder)
    copies = LastGoodCopies(tmp_path / "copies")
    good = Grammar.load(folder, copies=copies)
    line = append(folder / "commands.grammar", "=[broken\n")
    grammar = Grammar.load(folder, copies=copies)
    assert grammar.rules.keys() == good.rules.keys() and grammar.vocabulary == good.vocabulary
    assert len(grammar.warnings) == 1 and f"commands.grammar:{line}:" in grammar.warnings[0]
    with pytest.raises(GrammarError, match="no last good copy"):
        Grammar.load(folder, copies=LastGoodCopies(tmp_path / "none"))


def test_a_grammar_file_that_is_not_utf8_is_named_with_its_line(tmp_path):
    folder = tmp_path / "grammar"
    shutil.copytree(GRAMMAR_DIR, folder)
    line = append(folder / "objects.grammar", "")  # the line after the last
    with (folder / "objects.grammar").open("ab") as out:
        out.write(b"caf\xe9\n")
    with pytest.raises(GrammarError) as err:
        Grammar.load(folder)
    assert err.value.line == line and "not UTF-8" in str(err.value)


def test_supervisor_rules_that_cannot_be_ground_are_refused_with_file_and_line(tmp_path):
    path = tmp_path / "supervisor.lp"
    shutil.copy(RULES_DIR / "supervisor.lp", path)
    line = append(path, UNSAFE)
    with pytest.raises(RulesError) as err:
        SupervisorRules(path)
    assert f"{path}:{line}:" in str(err.value) and "unsafe" in str(err.value)


def test_an_emptied_supervisor_lp_is_refused_when_loaded(tmp_path):
    path = tmp_path / "supervisor.lp"
    path.write_text("")
    with pytest.raises(RulesError, match="expected one verdict, the rules gave 0"):
        SupervisorRules(path)

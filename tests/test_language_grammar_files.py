"""Grammar files in the paper's notation: what loads, what is rejected and where, reloading."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from eli_kg.language import Grammar, GrammarError, Parser
from eli_kg.paths import GRAMMAR_DIR

BASE = """\
=[top_level]
<attn> <request>
=[reply]
yes
=[attn]
Eli
=[request]
stop
"""


def write(folder: Path, **files: str) -> Path:
    for name, text in files.items():
        (folder / f"{name}.grammar").write_text(text, encoding="utf-8")
    return folder


def test_the_shipped_grammar_has_every_category_the_dialog_manager_reads():
    grammar = Grammar.load()
    for name in ("CMD", "QUERY", "FACT", "POINT", "PRON", "REF", "ANSWER", "COLOR", "SIZE", "POSITION",
                 "NAME", "DICT", "VERB", "ACT-0", "ACT-1", "NEW-ACT", "FINISH", "CORRECT"):
        assert name in grammar.rules and grammar.rules[name].is_slot
    assert not grammar.rules["desc"].is_slot


@pytest.mark.parametrize(
    ("bad", "line", "reason"),
    [
        ("grab\n", 1, "before any =[rule]"),
        ("=[x]\n<attn> (<request>\n", 2, "'(' without a matching ')'"),
        ("=[x]\n\n# fine\n<attn> <request>)\n", 4, "')' without"),
        ("=[x]\n<nothing>\n", 2, "undefined rule <nothing>"),
        ("=[x\ngrab\n", 1, "bad rule header"),
        ("=[x]\n<x> grab\n", 2, "left recursion"),
        ("=[x]\n(<y>) <x> grab\n=[y]\nnow\n", 2, "left recursion"),
        ("=[x]\ngrab ()\n", 2, "empty optional group"),
        ("=[x]\n(grab)\n", 2, "at least one element"),
        ("=[x]\ngrab <bad name>\n", 2, "cannot read"),
    ],
)
def test_a_malformed_grammar_is_rejected_with_file_line_and_reason(tmp_path, bad, line, reason):
    write(tmp_path, a_base=BASE, bad=bad)
    with pytest.raises(GrammarError) as caught:
        Grammar.load(tmp_path)
    assert caught.value.path.name == "bad.grammar"
    assert caught.value.line == line
    assert reason in caught.value.reason
    assert f"bad.grammar:{line}:" in str(caught.value)


def test_a_grammar_without_its_start_rule_is_rejected(tmp_path):
    write(tmp_path, only="=[attn]\nEli\n")
    with pytest.raises(GrammarError, match="top_level"):
        Grammar.load(tmp_path)


def test_an_empty_folder_is_rejected(tmp_path):
    with pytest.raises(GrammarError, match="no \\*.grammar files"):
        Grammar.load(tmp_path)


def test_comments_blank_lines_and_the_papers_header_spelling_are_accepted(tmp_path):
    write(tmp_path, a=BASE + "# a comment\n\n=<FACT>   # Fig. 9 writes it this way\nis called  # trailing comment\n")
    grammar = Grammar.load(tmp_path)
    assert [e.source for e in grammar.rules["FACT"].expansions] == ["is called"]
    assert grammar.rules["FACT"].expansions[0].value == "is_called"


def test_a_rule_written_in_two_files_gets_both_sets_of_expansions(tmp_path):
    shutil.copytree(GRAMMAR_DIR, tmp_path / "g")
    write(tmp_path / "g", zz_mine="=[hand_grab]\nsnatch\nnab\n")
    parser = Parser(Grammar.load(tmp_path / "g"))
    assert dict(parser.parse("Eli, snatch the red thing").slots) == {"CMD": "hand_grab", "COLOR": "red"}
    assert dict(parser.parse("Eli, grab the red thing").slots) == {"CMD": "hand_grab", "COLOR": "red"}


def test_a_broken_edit_keeps_the_last_good_grammar_in_use(tmp_path):
    folder = tmp_path / "g"
    shutil.copytree(GRAMMAR_DIR, folder)
    good = Grammar.load(folder)
    path = folder / "commands.grammar"
    path.write_text(path.read_text(encoding="utf-8") + "\n=[hand_grab]\nyank (it\n", encoding="utf-8")
    outcome = Grammar.reload(folder, good)
    assert outcome.grammar is good
    assert outcome.error is not None and outcome.error.path == path
    assert outcome.error.line == len(path.read_text(encoding="utf-8").splitlines())
    assert Parser(outcome.grammar).parse("Eli, grab it").ok


def test_a_fixed_edit_is_picked_up_on_reload(tmp_path):
    folder = tmp_path / "g"
    shutil.copytree(GRAMMAR_DIR, folder)
    good = Grammar.load(folder)
    write(folder, zz_mine="=[hand_grab]\nyank\n")
    outcome = Grammar.reload(folder, good)
    assert outcome.error is None
    assert dict(Parser(outcome.grammar).parse("Eli, yank it").slots) == {"CMD": "hand_grab", "PRON": "it"}


def test_slot_values_are_rule_names_from_the_files(tmp_path):
    folder = tmp_path / "g"
    shutil.copytree(GRAMMAR_DIR, folder)
    text = (folder / "commands.grammar").read_text(encoding="utf-8")
    (folder / "commands.grammar").write_text(text.replace("<hand_grab>", "<hand_take>").replace("=[hand_grab]", "=[hand_take]"))
    assert dict(Parser(Grammar.load(folder)).parse("Eli, grab it").slots) == {"CMD": "hand_take", "PRON": "it"}

"""`eli parse TEXT`: the tree and slots for people editing the grammar."""

from __future__ import annotations

import json

from eli_kg.cli import main


def test_eli_parse_prints_the_slots_and_the_tree(capsys):
    assert main(["parse", "Eli, please grab the blue bottle now."]) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[0] == "slots: CMD=hand_grab COLOR=blue"
    assert "<hand_grab>" in out and '"grab"' in out


def test_eli_parse_json_gives_slots_and_tree(capsys):
    assert main(["parse", "--json", "--learn", "ACT-1=poke", "Eli, poke the red object"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["ok"] and data["slots"] == {"ACT-1": "poke", "COLOR": "red"}
    assert data["tree"]["label"] == "top_level"


def test_eli_parse_says_when_an_utterance_is_ignored_or_does_not_fit(capsys):
    assert main(["parse", "grab the blue bottle"]) == 1
    assert "Eli" in capsys.readouterr().out
    assert main(["parse", "--json", "Eli, grab the red is"]) == 1
    assert json.loads(capsys.readouterr().out)["first_bad_word"] == "is"


def test_eli_parse_answers_a_pending_question(capsys):
    assert main(["parse", "--answer", "--json", "No, the other one."]) == 0
    assert json.loads(capsys.readouterr().out)["slots"] == {"ANSWER": "no", "REF": "other"}


def test_eli_parse_rejects_a_broken_grammar_folder_with_file_and_line(tmp_path, capsys):
    (tmp_path / "bad.grammar").write_text("=[top_level]\n<attn (oops\n", encoding="utf-8")
    assert main(["parse", "--grammar", str(tmp_path), "Eli, stop"]) == 2
    assert "bad.grammar:2:" in capsys.readouterr().err


def test_eli_parse_rejects_a_bad_learn_option_clearly(capsys):
    assert main(["parse", "--learn", "VERBS=poke", "Eli, poke it"]) == 2
    assert "CATEGORY=WORD" in capsys.readouterr().err

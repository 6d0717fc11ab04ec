"""`eli bench parse` runs its utterances against a grown lexicon and reports medians."""

from __future__ import annotations

from eli_kg.cli import main


def test_the_parse_benchmark_parses_every_utterance_and_reports_a_median(capsys):
    assert main(["bench", "parse", "--names", "40", "--repeat", "2"]) == 0
    out = capsys.readouterr().out
    assert "40 learned names" in out and "NOT PARSED" not in out
    assert any(line.startswith("median ") for line in out.splitlines())
    assert "ratio" in out.strip().splitlines()[-1]

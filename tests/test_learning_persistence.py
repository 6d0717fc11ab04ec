"""What the robot learns survives the process: a second `eli chat` on the same memory
knows the names and verbs, `eli sparql` shows them, and a kill -9 in the middle of a
lesson loses no step that was already acknowledged."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
from pathlib import Path

ELI = [sys.executable, "-m", "eli_kg.cli"]


def chat(memory: Path, lifelog: Path, script: Path) -> list[dict]:
    done = subprocess.run([*ELI, "chat", "--scene", "fig20", "--memory", str(memory), "--lifelog", str(lifelog),
                           "--script", str(script), "--json"], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return [json.loads(line) for line in done.stdout.splitlines() if line.startswith("{")]


def next_record(stream) -> dict:
    """The next JSON turn record on a chat's stdout (other lines, e.g. pybullet's banner, skipped)."""
    while True:
        line = stream.readline()
        if not line:
            raise EOFError("eli chat ended before answering")
        if line.startswith("{"):
            return json.loads(line)


def test_a_second_process_uses_what_the_first_learned(tmp_path):
    memory, lifelog = tmp_path / "memory", tmp_path / "lifelog"
    lifelog.mkdir()
    teach = tmp_path / "teach.txt"
    teach.write_text("Eli, the object on the right is called Tylenol.\nEli, poke the thing in the middle.\n"
                     "Eli, point at it.\nEli, extend your hand.\nEli, retract your hand.\n"
                     "Eli, that is how you poke something.\n")
    assert chat(memory, lifelog, teach)[-1]["say"] == "Okay. Now I know how to poke something."
    use = tmp_path / "use.txt"
    use.write_text("Eli, poke the Tylenol.\n")
    (record,) = chat(memory, lifelog, use)
    assert record["slots"] == {"ACT-1": "poke", "NAME": "Tylenol"}
    assert [(a["routine"], a["truth"]) for a in record["actions"]][:2] == [("TablePoint", "tylenol"),
                                                                          ("ExtendHand", "tylenol")]
    shown = subprocess.run([*ELI, "sparql", "--memory", str(memory), "--format", "json",
                            "SELECT ?verb ?routine WHERE { GRAPH <https://w3id.org/eli-kg/graph/procedures> "
                            "{ ?p eli:verbText ?verb ; eli:steps/rdf:rest*/rdf:first ?s . ?s eli:routine ?routine } }"],
                           capture_output=True, text=True, timeout=120, check=True)
    assert "poke" in shown.stdout and "TablePoint" in shown.stdout and "ExtendHand" in shown.stdout


def test_a_kill_in_the_middle_of_a_lesson_keeps_the_acknowledged_steps(tmp_path):
    memory, lifelog = tmp_path / "memory", tmp_path / "lifelog"
    lifelog.mkdir()
    process = subprocess.Popen([*ELI, "chat", "--scene", "fig20", "--memory", str(memory), "--lifelog", str(lifelog),
                                "--json"], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    assert process.stdin is not None and process.stdout is not None
    replies = []
    for line in ("Eli, poke the thing in the middle.", "Eli, point at it.", "Eli, extend your hand."):
        process.stdin.write(line + "\n")
        process.stdin.flush()
        replies.append(next_record(process.stdout))
    os.kill(process.pid, signal.SIGKILL)
    process.wait(timeout=30)
    assert replies[0]["say"] == "I don't know how to poke something."
    finish = tmp_path / "finish.txt"
    finish.write_text("Eli, retract your hand.\nEli, that is how you poke something.\nEli, poke the object on the left.\n")
    records = chat(memory, lifelog, finish)
    assert records[1]["say"] == "Okay. Now I know how to poke something."
    assert [a["routine"] for a in records[2]["actions"]] == ["TablePoint", "ExtendHand", "ExtendHand"]
    assert [a["numbers"] for a in records[2]["actions"]] == [[1.0], [1.0], [-1.0]]

"""Speech goes through the same turn as typed text: `@say FILE.wav` in a replay."""

from __future__ import annotations

import pytest

from eli_kg.clock import FixedClock
from eli_kg.dialog.session import Session
from eli_kg.dialog.voice import VoiceInput
from eli_kg.memory import Memory
from eli_kg.speech.tts import Voice, synthesize
from eli_kg.supervisor.local import open_supervisor


def speak_to_file(text: str, path) -> None:
    synthesize(text, path, Voice("mb-us1", 140))   # an MBROLA voice: diphones recorded from a person


@pytest.fixture
def session(tmp_path):
    """The Fig. 14 table on a memory of its own."""
    with Memory.open(str(tmp_path / "memory")) as memory:
        opened = Session.open("fig14", memory, FixedClock(), open_supervisor(None, tmp_path))
        try:
            yield opened
        finally:
            opened.close()


def test_a_spoken_question_is_answered_like_a_typed_one(session, tmp_path):
    wav = tmp_path / "question.wav"
    speak_to_file("Eli, what color is the object on the left?", wav)
    record = VoiceInput(session.agent).turn_from_file(wav)
    typed = session.say("Eli, what color is the object on the left?")
    assert record.heard.startswith("eli") and record.utterance == str(wav)
    assert record.slots == typed.slots == {"QUERY": "what_color", "POSITION": "left"}
    assert record.say == "It's blue."


def test_speech_without_the_attention_word_does_nothing(session, tmp_path):
    wav = tmp_path / "chatter.wav"
    speak_to_file("grab the white thing", wav)
    record = VoiceInput(session.agent).turn_from_file(wav)
    assert record.actions == () and record.say == ""


def test_a_script_recording_that_cannot_be_read_is_named_with_its_line(tmp_path, capsys):
    from eli_kg import cli

    script = tmp_path / "replay.txt"
    script.write_text("# a recording that is not there\n@say missing.wav\n")
    status = cli.main(["chat", "--scene", "fig14", "--script", str(script), "--memory", "memory:",
                       "--lifelog", str(tmp_path / "lifelog")])
    assert status == 2
    assert f"{script}:2: missing.wav: no such file" in capsys.readouterr().err


def grasped(record) -> list[str | None]:
    return [a.truth for a in record.actions if a.routine == "GrabCycle" and a.status == "done"]


def test_speech_made_out_only_on_a_second_hearing_is_asked_about_and_done_on_yes(session, tmp_path, monkeypatch):
    import numpy as np

    import eli_kg.speech.asr as asr_module

    wav = tmp_path / "grab.wav"
    speak_to_file("Eli, grab the object on the left.", wav)
    monkeypatch.setattr(asr_module, "gate_noise", np.zeros_like)   # the first hearing gets nothing
    asked = VoiceInput(session.agent).turn_from_file(wav)
    assert asked.slots == {"CMD": "hand_grab", "POSITION": "left"}
    assert asked.say == f'Did you say "{asked.heard}"?'
    assert asked.actions == () and asked.decision == "ask:heard"
    done = session.say("Yes.")
    assert grasped(done) == ["blue_block"]   # the physics says the arm took the blue block


def test_no_to_did_you_say_does_nothing_and_asks_to_hear_it_again(session):
    asked = session.agent.turn("(spoken)", heard="eli grab the blue thing", unsure=True)
    assert asked.say == 'Did you say "eli grab the blue thing"?'
    declined = session.say("No.")
    assert declined.say == "Sorry. Please say it again." and declined.actions == ()
    assert session.say("Yes.").actions == ()   # the question is settled: a later "yes" does nothing


def test_an_unsure_question_is_answered_and_an_unsure_stop_is_not_held_up(session):
    answered = session.agent.turn("(spoken)", heard="eli what color is the object on the left", unsure=True)
    assert answered.say == "It's blue."
    stopped = session.agent.turn("(spoken)", heard="eli stop", unsure=True)
    assert stopped.decision == "stop"


def test_a_sure_hearing_is_done_without_asking(session):
    done = session.agent.turn("(spoken)", heard="eli grab the blue thing")
    assert grasped(done) == ["blue_block"]


def test_an_unsure_request_with_a_pointing_gesture_is_done_at_once(session):
    # the gesture counts for its own utterance only, so it cannot wait for a "yes"
    assert session.point_at("white_box") is not None
    done = session.agent.turn("(spoken)", heard="eli grab that object", unsure=True)
    assert done.decision != "ask:heard" and grasped(done) == ["white_box"]


def test_a_spoken_question_of_the_grown_grammar_is_answered(session, tmp_path):
    wav = tmp_path / "biggest.wav"
    speak_to_file("Eli, which object is the biggest?", wav)
    record = VoiceInput(session.agent).turn_from_file(wav)
    assert record.slots == {"WHICH": "which", "SIZE": "big"}
    assert record.say.startswith("This one: ")
    assert [a.truth for a in record.actions if a.routine == "Point"] == ["lettuce"]


def test_the_recognizer_follows_an_edited_grammar(session, tmp_path):
    import shutil

    from eli_kg.language import Grammar
    from eli_kg.paths import GRAMMAR_DIR

    voice = VoiceInput(session.agent)
    before = voice.recognizer()
    assert "snatch" not in before.grammar.words()
    edited = tmp_path / "grammar"
    shutil.copytree(GRAMMAR_DIR, edited)
    commands = edited / "commands.grammar"
    commands.write_text(commands.read_text().replace("=[hand_grab]\ngrab\n", "=[hand_grab]\ngrab\nsnatch\n"))
    session.agent.grammar = Grammar.load(edited)  # as the agent does when a grammar file is edited
    after = voice.recognizer()
    assert after is not before and "snatch" in after.grammar.words()

"""Spoken figure utterances, synthesized with espeak-ng, are heard as the words typed.

The voices are espeak-ng's MBROLA diphone voices (mb-us1, mb-us3: diphones recorded
from people), the nearer stand-in for a person that pocketsphinx's model, trained on
people, can follow. The grammar here is tests/data/speech/figures.jsgf (the figures'
utterances), so the test measures the recognizer, not the live grammar. Accuracy
targets live in `eli bench asr`; this file asserts exact text on a fixed clean subset
and a floor over every utterance, clean and with noise at 10 dB.
"""

import re
import string
from pathlib import Path

import pytest

from eli_kg.bench.asr import figure_lexicon, same_slots
from eli_kg.speech.asr import SEARCH_NAME, Recognizer
from eli_kg.speech.audio import read_audio
from eli_kg.speech.noise import add_noise
from eli_kg.speech.tts import Voice, espeak_missing, mbrola_missing, synthesize

DATA = Path(__file__).parent / "data" / "speech"
UTTERANCES = [line for line in (DATA / "figure_utterances.txt").read_text().splitlines()
              if line and not line.startswith("#")]
DICTATION = [line for line in (DATA / "dictation.txt").read_text().splitlines() if line]
VOICES = [Voice("mb-us1", 150), Voice("mb-us3", 130)]
# Clean utterances this recognizer gets word for word in the first voice.
RELIABLE = [
    "Eli, what color is the object on the left?",
    "Eli, grab the white thing.",
    "Eli, that is aspirin.",
    "Eli, how many Advil do you see?",
    "Eli, the object on the right is called Tums.",
    "Eli, poke the thing in the middle.",
    "Eli, that is how you poke something.",
]


def words(text: str) -> str:
    return " ".join(re.sub(r"[^a-z' ]", " ", text.lower()).split())


def figures_jsgf(names: list[str]) -> str:
    return string.Template((DATA / "figures.jsgf").read_text()).substitute(
        names=" | ".join(names), dictation=" | ".join(DICTATION))


@pytest.fixture(scope="module")
def recognizer() -> Recognizer:
    assert not espeak_missing(), "the speech tests need espeak-ng (make debs)"
    assert not mbrola_missing(VOICES[0].name), "the speech tests need mbrola and mbrola-us1, us3 (make debs)"
    return Recognizer(figures_jsgf(["Tylenol", "Advil", "aspirin"]))


@pytest.fixture(scope="module")
def recordings(tmp_path_factory):
    folder = tmp_path_factory.mktemp("speech")
    out = {}
    for v, voice in enumerate(VOICES):
        for i, text in enumerate(UTTERANCES):
            out[(voice, text)] = read_audio(synthesize(text, folder / f"{v}_{i}.wav", voice))
    return out


@pytest.mark.parametrize("text", RELIABLE)
def test_a_clean_figure_utterance_is_heard_word_for_word(recognizer, recordings, text):
    assert recognizer.recognize_pcm(recordings[(VOICES[0], text)]).text == words(text)


def test_most_figure_utterances_are_heard_right_clean_and_in_noise(recognizer, recordings):
    clean = sum(recognizer.recognize_pcm(pcm).text == words(text) for (_v, text), pcm in recordings.items())
    noisy = sum(recognizer.recognize_pcm(add_noise(pcm, 10.0, seed=i)).text == words(text)
                for i, ((_v, text), pcm) in enumerate(recordings.items()))
    print(f"figures grammar, word for word: clean {clean}/{len(recordings)}, 10 dB white noise {noisy}")
    assert clean >= 0.7 * len(recordings)   # measured 42/50
    assert noisy >= 0.45 * len(recordings)  # measured 27/50 (sox white noise)


def test_a_name_learned_just_now_is_heard_once_the_grammar_is_exported_again(recognizer, tmp_path):
    pcm = read_audio(synthesize("Eli, how many Zorbex do you see?", tmp_path / "zorbex.wav", VOICES[0]))
    assert "zorbex" not in recognizer.recognize_pcm(pcm).text
    learned = recognizer.with_grammar(figures_jsgf(["Tylenol", "Advil", "aspirin", "Zorbex"]))
    assert learned.unpronounceable == ()
    assert "zorbex" in learned.recognize_pcm(pcm).text


def test_the_same_recording_is_heard_the_same_whatever_was_heard_before(recognizer, recordings):
    import numpy as np

    noisy = add_noise(recordings[(VOICES[0], "Eli, grab that object.")], 10.0, seed=7)
    loud_hiss = np.random.default_rng(1).normal(0, 6000, 48000).astype(np.int16)
    alone = recognizer.recognize_pcm(noisy).text
    recognizer.recognize_pcm(loud_hiss)   # without a fresh front end, this changed what came next
    assert recognizer.recognize_pcm(noisy).text == alone


def test_silence_is_heard_as_nothing(recognizer):
    import numpy as np

    assert recognizer.recognize_pcm(np.zeros(16000, np.int16)).text == ""


def test_an_utterance_without_the_attention_word_is_heard_without_it(recognizer, tmp_path):
    pcm = read_audio(synthesize("Grab the white thing.", tmp_path / "bare.wav", VOICES[0]))
    assert not recognizer.recognize_pcm(pcm).text.startswith(("eli", "robot"))


@pytest.fixture(scope="module")
def live():
    """The live grammar with the words the figures teach, its parser, and a recognizer for it."""
    from eli_kg.language import Grammar, Parser, export_jsgf, load_dictation_words

    grammar = Grammar.load()
    lexicon = figure_lexicon()
    return Parser(grammar, lexicon), Recognizer(export_jsgf(grammar, lexicon, load_dictation_words()))


def test_the_live_grammar_is_decoded_by_its_ngram_model(live, recordings):
    # speed is measured by `eli bench asr`, never asserted here
    parser, recognizer = live
    assert recognizer.search == "ngram"
    text = "Eli, how many Advil do you see?"
    heard = recognizer.recognize_pcm(recordings[(VOICES[0], text)])
    assert parser.parse(heard.text).slots == parser.parse(text).slots


def test_what_the_live_recognizer_hears_is_always_in_the_grammar(live, recordings):
    parser, recognizer = live
    for text in UTTERANCES[:8]:
        heard = recognizer.recognize_pcm(recordings[(VOICES[1], text)]).text
        assert heard == "" or parser.parse(heard, expecting_answer=True).ok, heard


def test_many_figure_utterances_reach_the_typed_slots_under_the_live_grammar_clean_and_in_noise(live, recordings):
    parser, recognizer = live

    def same(heard, text):
        return same_slots(parser, heard, text)

    right = sum(same(recognizer.recognize_pcm(pcm).text, text) for (_v, text), pcm in recordings.items())
    pink = sum(same(recognizer.recognize_pcm(add_noise(pcm, 10.0, seed=i, colour="pink")).text, text)
               for i, ((_v, text), pcm) in enumerate(recordings.items()))
    print(f"live grammar, to the typed slots: clean {right}/{len(recordings)}, 10 dB pink noise {pink}")
    assert right >= 0.8 * len(recordings)   # measured 48/50
    assert pink >= 0.6 * len(recordings)    # measured 42/50


def test_a_name_learned_just_now_is_heard_under_the_live_grammar(live, tmp_path):
    from eli_kg.language import Grammar, LearnedWord, Parser, export_jsgf, load_dictation_words

    _parser, recognizer = live
    pcm = read_audio(synthesize("Eli, give me the Zorbex.", tmp_path / "zorbex.wav", VOICES[0]))
    assert "zorbex" not in recognizer.recognize_pcm(pcm).text.split()
    lexicon = figure_lexicon().with_word(LearnedWord("Zorbex", "NAME"))
    learned = recognizer.with_grammar(export_jsgf(Grammar.load(), lexicon, load_dictation_words()))
    heard = learned.recognize_pcm(pcm).text
    assert Parser(Grammar.load(), lexicon).parse(heard).slots.get("NAME") == "Zorbex", heard


class _Hypothesis:
    def __init__(self, hypstr: str) -> None:
        self.hypstr = hypstr


class _DecoderHearing:
    """A decoder stand-in: for each utterance in turn, a best guess and an N-best list
    (the last one again for any further utterance), the same in both of its searches."""

    def __init__(self, *hearings: tuple[str, list[str]]) -> None:
        self.hearings = list(hearings)
        self.best, self.rest = "", []
        self.search = ""

    def start_utt(self):
        if self.search != SEARCH_NAME:   # the model of every sentence hears the same utterance again
            self.best, self.rest = self.hearings.pop(0) if len(self.hearings) > 1 else self.hearings[0]

    def hyp(self):
        return _Hypothesis(self.best)

    def nbest(self):
        return iter(_Hypothesis(h) for h in self.rest)

    def reinit_feat(self): pass
    def activate_search(self, name):
        self.search = name
    def process_raw(self, *_args, **_kwargs): pass
    def end_utt(self): pass


def test_when_nothing_heard_through_the_gate_is_in_the_grammar_the_robot_listens_again_with_rnnoise(
        live, monkeypatch):
    import numpy as np

    import eli_kg.speech.asr as asr_module

    _parser, recognizer = live
    recording = np.arange(16000).astype(np.int16)
    cleaned_again = []
    monkeypatch.setattr(asr_module, "gate_noise", np.zeros_like)
    monkeypatch.setattr(asr_module, "suppress_noise", lambda pcm: cleaned_again.append(pcm.copy()) or pcm)
    monkeypatch.setattr(recognizer, "_decoder", _DecoderHearing(("eli grab grab", ["grab eli grab"]),
                                                                ("eli grab the white thing", [])))
    assert recognizer.recognize_pcm(recording).text == "eli grab the white thing"
    # RNNoise hears the recording itself, not what the gate left of it
    assert len(cleaned_again) == 1 and np.array_equal(cleaned_again[0], recording)


def test_the_second_hearing_through_rnnoise_hears_a_real_recording(live, recordings, monkeypatch):
    import numpy as np

    import eli_kg.speech.asr as asr_module

    parser, recognizer = live
    text = "Eli, extend your hand."
    monkeypatch.setattr(asr_module, "gate_noise", np.zeros_like)   # a gate that loses everything
    heard = recognizer.recognize_pcm(recordings[(VOICES[0], text)]).text
    assert heard and parser.parse(heard).slots == parser.parse(text).slots


def test_a_first_hearing_in_the_grammar_is_taken_without_a_second(live, monkeypatch):
    import numpy as np

    import eli_kg.speech.asr as asr_module

    _parser, recognizer = live
    monkeypatch.setattr(asr_module, "suppress_noise", lambda pcm: pytest.fail("listened twice"))
    monkeypatch.setattr(recognizer, "_decoder", _DecoderHearing(("eli grab it", [])))
    assert recognizer.recognize_pcm(np.zeros(16000, np.int16)).text == "eli grab it"


def test_the_second_hearing_counts_only_when_its_best_guess_is_a_sentence_of_the_grammar(live, monkeypatch):
    import numpy as np

    _parser, recognizer = live
    monkeypatch.setattr(recognizer, "_decoder", _DecoderHearing(("eli grab grab", ["eli grab the white thing"])))
    pcm = np.zeros(16000, np.int16)
    assert recognizer._decode(pcm) == "eli grab the white thing"   # the first hearing searches its N-best list
    assert recognizer._decode(pcm, best_only=True) == ""
    recognizer._decoder.hearings = [("eli grab the red thing", [])]
    assert recognizer._decode(pcm, best_only=True) == "eli grab the red thing"


def test_a_recording_heard_as_nothing_twice_is_nothing(live, monkeypatch):
    import numpy as np

    _parser, recognizer = live
    monkeypatch.setattr(recognizer, "_decoder", _DecoderHearing(("eli grab grab", ["grab eli grab"])))
    assert recognizer.recognize_pcm(np.zeros(16000, np.int16)).text == ""

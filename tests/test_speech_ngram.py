"""The ARPA model built from grammar sentences is a proper back-off model."""

import math

from eli_kg.speech.ngram import NGramCounts, arpa_text

SENTENCES = [("eli", "grab", "it"), ("eli", "grab", "the", "cup"), ("robot", "give", "me", "it"),
             ("eli", "give", "me", "the", "cup")]
VOCABULARY = ["eli", "robot", "grab", "give", "me", "it", "the", "cup", "bottle"]


def read_arpa(text):
    prob, backoff = {}, {}
    order = 0
    for line in text.splitlines():
        if line.endswith("-grams:"):
            order = int(line[1])
            continue
        fields = line.split()
        if order and len(fields) >= order + 1 and not line.startswith("\\"):
            gram = tuple(fields[1:order + 1])
            prob[gram] = 10 ** float(fields[0])
            if len(fields) > order + 1:
                backoff[gram] = 10 ** float(fields[order + 1])
    return prob, backoff


def p(prob, backoff, gram):
    if gram in prob:
        return prob[gram]
    if len(gram) == 1:
        return 0.0
    return backoff.get(gram[:-1], 1.0) * p(prob, backoff, gram[1:])


def test_every_history_gives_a_distribution_summing_to_one():
    text = arpa_text(NGramCounts.from_sentences(SENTENCES, 3), VOCABULARY)
    prob, backoff = read_arpa(text)
    predicted = VOCABULARY + ["</s>"]
    for history in [(), ("<s>",), ("eli",), ("<s>", "eli"), ("give", "me"), ("cup",), ("bottle",)]:
        total = sum(p(prob, backoff, history + (w,)) for w in predicted)
        assert math.isclose(total, 1.0, rel_tol=1e-3), (history, total)


def test_a_vocabulary_word_no_sentence_used_is_possible_but_unlikely():
    prob, _ = read_arpa(arpa_text(NGramCounts.from_sentences(SENTENCES, 3), VOCABULARY))
    assert 0 < prob[("bottle",)] < prob[("cup",)]


def test_the_header_counts_the_entries():
    text = arpa_text(NGramCounts.from_sentences(SENTENCES, 2), VOCABULARY)
    prob, _ = read_arpa(text)
    assert f"ngram 1={sum(1 for g in prob if len(g) == 1)}" in text
    assert f"ngram 2={sum(1 for g in prob if len(g) == 2)}" in text

"""Export the live grammar (learned words included) as JSGF for the speech recognizer.

Pocketsphinx can only hear words in its pronouncing dictionary, so `+` and `~` are drawn
from `grammar/dictation.words` (likely but unknown object and verb words); words the
dictionary lacks are left out, and `missing_words` says which.
"""

from __future__ import annotations

import re
from collections.abc import Collection, Sequence
from pathlib import Path

from eli_kg.language.grammar import (
    FREE_WORD_LIMIT,
    REPLY_RULE,
    START_RULE,
    Dictation,
    Element,
    FreeWords,
    Grammar,
    OneWord,
    Opt,
    Ref,
    Word,
    normalize_word,
)
from eli_kg.language.lexicon import Lexicon
from eli_kg.language.parser import tokenize
from eli_kg.paths import GRAMMAR_DIR

TOP_RULE = "top"
# Every rule is exported, procedures by talk too: the recognizer decodes the live grammar
# with n-gram models trained on its sentences (eli_kg/speech/asr.py), never as pocketsphinx's
# finite-state graph, which copies a rule at every use (past 10 GB with the procedures).
DICTATION_RULE = "dictation"
_JSGF_TOKEN = re.compile(r"^[a-z0-9][a-z0-9'\-.]*$")


def _dictation_lines(path: Path | str) -> list[tuple[str, str]]:
    """(word, phones) per line of a dictation file; phones are empty unless given after the word."""
    lines: list[tuple[str, str]] = []
    for raw in Path(path).read_text(encoding="utf-8").splitlines():
        fields = raw.split("#", 1)[0].split()
        if fields:
            lines.append((fields[0], " ".join(fields[1:])))
    return lines


def load_dictation_words(path: Path | str = GRAMMAR_DIR / "dictation.words") -> list[str]:
    """The likely-but-unknown words, one a line, `#` comments allowed, first spelling kept."""
    seen: dict[str, str] = {}
    for word, _phones in _dictation_lines(path):
        if normalize_word(word) and normalize_word(word) not in seen:
            seen[normalize_word(word)] = word
    return list(seen.values())


def load_dictation_pronunciations(path: Path | str = GRAMMAR_DIR / "dictation.words") -> dict[str, str]:
    """Lowercase word to ARPAbet phones, for dictation words cmudict lacks (pocketsphinx `add_word`)."""
    return {normalize_word(word): phones for word, phones in _dictation_lines(path) if phones}


def load_pronouncing_words(path: Path | str | None = None) -> frozenset[str]:
    """Words pocketsphinx can pronounce: the keys of its cmudict (alternates folded)."""
    if path is None:
        import pocketsphinx

        path = Path(pocketsphinx.get_model_path()) / "en-us" / "cmudict-en-us.dict"
    words: set[str] = set()
    with open(path, encoding="utf-8", errors="replace") as handle:
        for line in handle:
            head = line.split(" ", 1)[0]
            if head:
                words.add(head.split("(", 1)[0].lower())
    return frozenset(words)


def _rule_names(grammar: Grammar) -> dict[str, str]:
    names: dict[str, str] = {}
    taken = {TOP_RULE, DICTATION_RULE}
    for name in grammar.rules:
        base = re.sub(r"[^A-Za-z0-9_]", "_", name)
        candidate, n = base, 1
        while candidate in taken:
            n += 1
            candidate = f"{base}_{n}"
        taken.add(candidate)
        names[name] = candidate
    return names


def _usable(word: str, dictionary: Collection[str] | None) -> bool:
    return bool(_JSGF_TOKEN.match(word)) and (dictionary is None or word in dictionary)


def export_jsgf(
    grammar: Grammar,
    lexicon: Lexicon,
    dictation_words: Sequence[str],
    *,
    dictionary: Collection[str] | None = None,
    max_free_words: int = FREE_WORD_LIMIT,
) -> str:
    """The grammar as a JSGF document with public rule `<top>`; words lowercased.

    With `dictionary`, words it lacks are dropped with every expansion that needs them.
    """
    names = _rule_names(grammar)
    learned: dict[str, list[tuple[str, ...]]] = {}
    for category, words in lexicon.by_category().items():
        for word in words:
            for label in (word.label,) + word.hidden:
                tokens = tokenize(label)[0]
                if tokens:
                    learned.setdefault(category, []).append(tokens)

    heard = [
        w
        for w in dict.fromkeys(normalize_word(w) for w in dictation_words)
        if w and w not in grammar.vocabulary and _usable(w, dictionary)
    ]
    learned_ok = {
        name: [" ".join(tokens) for tokens in entries if all(_usable(t, dictionary) for t in tokens)]
        for name, entries in learned.items()
    }
    alive = _alive_rules(grammar, learned_ok, bool(heard), dictionary)

    def element(item: Element) -> str | None:
        """JSGF for one element, or None if the recognizer could never hear it."""
        if isinstance(item, Word):
            return item.text if _usable(item.text, dictionary) else None
        if isinstance(item, Ref):
            return f"<{names[item.name]}>" if item.name in alive else None
        if isinstance(item, Opt):
            inner = sequence(item.items)
            return f"[{inner}]" if inner else ""
        if isinstance(item, Dictation):
            return f"<{DICTATION_RULE}>+" if heard else None
        if isinstance(item, OneWord):
            return f"<{DICTATION_RULE}>" if heard else None
        if isinstance(item, FreeWords):
            text = ""
            for _ in range(min(item.limit, max_free_words) if heard else 0):
                text = f"[<{DICTATION_RULE}> {text}]".replace(" ]", "]")
            return text
        return None

    def sequence(items: tuple[Element, ...]) -> str | None:
        parts = [element(i) for i in items]
        if any(p is None for p in parts):
            return None
        return " ".join(p for p in parts if p)

    lines = ["#JSGF V1.0;", "", "grammar eli;", ""]
    lines.append(f"public <{TOP_RULE}> = <{names[START_RULE]}> | <{names[REPLY_RULE]}>;")
    for name, rule in grammar.rules.items():
        if name not in alive:
            continue
        alternatives = [seq for seq in (sequence(exp.items) for exp in rule.expansions) if seq]
        alternatives.extend(learned_ok.get(name, ()))
        lines.append(f"<{names[name]}> = {' | '.join(f'( {a} )' for a in alternatives)};")
    if heard:
        lines.append(f"<{DICTATION_RULE}> = {' | '.join(heard)};")
    return "\n".join(lines) + "\n"


def _alive_rules(
    grammar: Grammar, learned: dict[str, list[str]], dictation: bool, dictionary: Collection[str] | None
) -> frozenset[str]:
    """Rules with at least one expansion made only of hearable words (fixed point).

    Pocketsphinx rejects a whole rule that mentions <VOID>, so dead parts are left out instead.
    """
    alive: set[str] = {name for name, entries in learned.items() if entries and name in grammar.rules}

    def ok(items: tuple[Element, ...]) -> bool:
        for item in items:
            if isinstance(item, Word) and not _usable(item.text, dictionary):
                return False
            if isinstance(item, Ref) and item.name not in alive:
                return False
            if isinstance(item, (Dictation, OneWord)) and not dictation:
                return False
        return True

    changed = True
    while changed:
        changed = False
        for name, rule in grammar.rules.items():
            if name not in alive and any(ok(exp.items) for exp in rule.expansions):
                alive.add(name)
                changed = True
    return frozenset(alive)


def missing_words(
    grammar: Grammar, lexicon: Lexicon, dictation_words: Sequence[str], dictionary: Collection[str]
) -> list[str]:
    """Grammar, learned and dictation words the recognizer cannot hear, sorted."""
    wanted = set(grammar.vocabulary) | {normalize_word(w) for w in dictation_words}
    for word in lexicon.words:
        for label in (word.label,) + word.hidden:
            wanted |= set(tokenize(label)[0])
    return sorted(w for w in wanted if w and not _usable(w, dictionary))

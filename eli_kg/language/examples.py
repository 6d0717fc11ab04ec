"""Phrases drawn from the grammar itself: a rule's first expansion, said plainly.

Help's examples name commands by the live grammar's own words (`first_phrase(grammar,
"hand_grab")` is "grab"), so a grammar edit changes what the robot suggests.
"""

from __future__ import annotations

from eli_kg.language.grammar import Grammar, Opt, Ref, Word


def first_phrase(grammar: Grammar, rule: str, depth: int = 0) -> str | None:
    """The words of `rule`'s first expansion that needs no dictation, optional parts left
    out and references followed the same way; None if every expansion needs dictation."""
    found = grammar.rules.get(rule)
    if found is None or depth > 20:
        return None
    for expansion in found.expansions:
        words: list[str] = []
        for item in expansion.items:
            if isinstance(item, Word):
                words.append(item.spelling)
            elif isinstance(item, Ref):
                inner = first_phrase(grammar, item.name, depth + 1)
                if inner is None:
                    break
                words.append(inner)
            elif not isinstance(item, Opt):
                break  # dictation or free words: no plain phrase
        else:
            if words:
                return " ".join(words)
    return None

"""'What can you do?' / 'help': a few sentences the robot understands (data/templates/help.toml).

Examples are filled from the live grammar (a rule's first expansion), the table (a colour
that is there) and what was learned (names and verbs), and each is parsed with the live
parser before it is offered: what the robot suggests, it understands.
"""

from __future__ import annotations

import string
import tomllib
from dataclasses import dataclass
from pathlib import Path

from eli_kg.language import Parser
from eli_kg.language.examples import first_phrase
from eli_kg.language.lexicon import LearnedWord
from eli_kg.paths import TEMPLATES_DIR
from eli_kg.scene_bridge import SceneSnapshot

HELP_FILE = TEMPLATES_DIR / "help.toml"
ATTENTION = "Eli"  # said before each example when it is checked, as a person would


@dataclass(frozen=True)
class LearnedExample:
    category: str
    most: int
    text: str


@dataclass(frozen=True)
class HelpTemplates:
    """help.toml: sentence templates, how many to say, and verbs to suggest teaching."""

    examples: tuple[str, ...]
    learned: tuple[LearnedExample, ...]
    count: int
    new_verbs: tuple[str, ...]

    @classmethod
    def load(cls, path: Path = HELP_FILE) -> HelpTemplates:
        try:
            data = tomllib.loads(path.read_text(encoding="utf-8"))
            return cls(tuple(str(e["text"]) for e in data.get("example", [])),
                       tuple(LearnedExample(str(e["category"]), int(e.get("most", 1)), str(e["text"]))
                             for e in data.get("learned", [])),
                       int(data.get("count", 4)), tuple(str(v) for v in data.get("new_verbs", ())))
        except (tomllib.TOMLDecodeError, KeyError, TypeError, ValueError) as err:
            raise ValueError(f"{path}: {err}") from None


def examples(templates: HelpTemplates, parser: Parser, scene: SceneSnapshot) -> list[str]:
    """The example sentences to offer, those with learned words last; every one parses."""
    grammar, lexicon = parser.grammar, parser.lexicon
    learned_words = {w.label.lower() for w in lexicon.words}
    fields = {
        "color": _table_color(scene) or first_phrase(grammar, "COLOR") or "red",
        "name": first_phrase(grammar, "NAME") or "",
        "new_verb": next((v for v in templates.new_verbs if v.lower() not in learned_words), ""),
    }
    chosen = [s for s in (_fill(t, fields, parser) for t in templates.examples) if s][:templates.count]
    by_category = lexicon.by_category()
    for example in templates.learned:
        words = by_category.get(example.category, ())
        # most recent first; words learned at the same moment: the later in the lexicon first
        recent = [w for _, w in sorted(enumerate(words), key=lambda e: (_recency(e[1]), e[0]), reverse=True)]
        recent = recent[:example.most]
        chosen += [s for s in (_fill(example.text, fields | {"word": w.label}, parser) for w in recent) if s]
    return list(dict.fromkeys(chosen))


def _recency(word: LearnedWord) -> float:
    return word.learned_at.timestamp() if word.learned_at is not None else 0.0


def _table_color(scene: SceneSnapshot) -> str | None:
    views = sorted(scene.objects.values(), key=lambda v: v.detected.base_px[0])
    return views[0].detected.colors.dominant if views else None


def _fill(template: str, fields: dict[str, str], parser: Parser) -> str | None:
    """The template with its {fields} filled, if the live parser understands it; else None."""
    values: dict[str, str] = {}
    for _, name, _, _ in string.Formatter().parse(template):
        if not name:
            continue
        value = fields.get(name) or first_phrase(parser.grammar, name)
        if not value:
            return None
        values[name] = value
    sentence = template.format(**values)
    return sentence if parser.parse(f"{ATTENTION}, {sentence}").ok else None

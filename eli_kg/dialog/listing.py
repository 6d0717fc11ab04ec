"""Objects said back as a list, the way a person would list them (issue 20).

"I see four things: the Tylenol, a blue box, a white bottle and a big green thing." Each
object gets its best description: its learned name first, else its graded size word (from
the rules: only the clearly big or small get one), main colour and a shape noun; objects
described alike are counted together ("two white bottles").
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from rdflib import URIRef

from eli_kg.dialog.describe import shape_noun
from eli_kg.replies import Replies
from eli_kg.scene_bridge import SceneObjectView

SIZE_WORDS = {"big": "big", "small": "small"}  # graded sizes said in a description (medium is not)
_VOWELS = "aeiou"  # "an orange box"


@dataclass(frozen=True)
class Description:
    """What one object is called in a list: a learned name, or size, colour and noun."""

    name: str | None
    size: str | None
    color: str
    noun: str

    def said(self, replies: Replies, count: int) -> str:
        """'the Tylenol', 'a white bottle', 'two white bottles', 'three Advil'."""
        if self.name is not None:
            return replies.phrase("object_named", name=self.name) if count == 1 else f"{replies.number(count)} {self.name}"
        words = [w for w in (self.size, self.color) if w]
        if count == 1:
            words.append(self.noun)
            article = "an" if words[0][0] in _VOWELS else "a"
            return " ".join([article] + words)
        return " ".join([replies.number(count)] + words + [replies.plural(self.noun)])


def description(replies: Replies, view: SceneObjectView, size: str | None) -> Description:
    """An object's best description; `size` is its graded size from the rules (big | medium | small)."""
    if view.model is not None:
        return Description(view.model.name, None, "", "")
    colors = view.detected.colors.description
    return Description(None, SIZE_WORDS.get(size or ""), colors.split()[0] if colors else "", shape_noun(replies, view))


def list_objects(replies: Replies, views: Sequence[SceneObjectView], sizes: Mapping[URIRef, str]) -> str:
    """The objects as one list, learned names first, then left to right; alike ones counted together."""
    ordered = sorted(views, key=lambda v: (v.model is None, v.detected.base_px[0]))
    counts: dict[Description, int] = {}
    for view in ordered:
        said = description(replies, view, sizes.get(view.iri))
        counts[said] = counts.get(said, 0) + 1
    return replies.listed(tuple(said.said(replies, count) for said, count in counts.items()))


def colors_of(views: Sequence[SceneObjectView]) -> list[str]:
    """The colour descriptions of the objects, each said once: plain colours first, then left to right."""
    seen: dict[str, None] = {}
    for view in sorted(views, key=lambda v: (len(v.detected.colors.description.split()), v.detected.base_px[0])):
        seen.setdefault(view.detected.colors.description, None)
    return list(seen)

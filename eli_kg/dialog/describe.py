"""Objects and noun phrases said back in words, from the [phrase] pieces of replies.toml.

An object as the person would name it: "the Tylenol", "the white bottle" (a learned name
first; otherwise its main colour and a shape noun from what the depth image showed: a box;
a cylinder taller than wide is a bottle, else a can). A noun phrase as it was said: "any
Tylenol", "a white thing on the left", "that".
"""

from __future__ import annotations

from eli_kg.interpret import NounPhrase
from eli_kg.replies import Replies
from eli_kg.scene_bridge import SceneObjectView

BOTTLE_ASPECT = 1.3  # a cylinder this many times taller than wide is a bottle


def shape_noun(replies: Replies, view: SceneObjectView) -> str:
    solid = view.detected.solid
    if solid is None:
        return replies.phrase("shape_unknown")
    if solid.shape == "box":
        return replies.phrase("shape_box")
    return replies.phrase("shape_bottle" if solid.height >= BOTTLE_ASPECT * solid.width else "shape_can")


def object_words(replies: Replies, view: SceneObjectView | None) -> str:
    """'the Tylenol', 'the white bottle', 'the blue box'; 'something' when nothing is known."""
    if view is None:
        return replies.phrase("object_unknown")
    if view.model is not None:
        return replies.phrase("object_named", name=view.model.name)
    color = view.detected.colors.description.split()[0] if view.detected.colors.description else ""
    return replies.phrase("object_seen", color=color, shape=shape_noun(replies, view))


def noun_phrase_words(replies: Replies, np: NounPhrase) -> str:
    """A noun phrase said back: "any white thing", "any Tylenol", "that"."""
    if np.name or np.dictated:
        return replies.phrase("np_named", name=np.name or np.dictated)
    adjectives = " ".join(w for w in (np.size, np.color) if w)
    if np.position:
        if np.position == "middle":
            return replies.phrase("np_in_middle", adjectives=adjectives)
        return replies.phrase("np_at", adjectives=adjectives, position=np.position)
    if adjectives:
        return replies.phrase("np_thing", adjectives=adjectives)
    return replies.phrase("np_that")

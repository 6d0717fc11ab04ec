"""Objects and noun phrases said back in words, from the [phrase] pieces of replies.toml.

An object as the person would name it: "the Tylenol", "the white bottle" (a learned name
first; otherwise its main colour and a shape noun from what the depth image showed: a box;
a cylinder taller than wide is a bottle, else a can; one about as tall as wide a ball, by
the thresholds rules/measures.lp names shapes with, data/spatial.toml). A noun phrase as it
was said: "any Tylenol", "a white thing on the left", "a tall white box", "that".
"""

from __future__ import annotations

from eli_kg.interpret import NounPhrase
from eli_kg.reasoning.spatial import load_spatial
from eli_kg.replies import Replies
from eli_kg.scene_bridge import SceneObjectView

BOTTLE_ASPECT = 1.3  # a cylinder this many times taller than wide is a bottle
# each relation and comparative of rules/relations.lp, and the phrase that says it (or its opposite)
RELATION_PHRASES = {"next_to": "rel_next_to", "left_of": "rel_left_of", "right_of": "rel_right_of",
                    "in_front_of": "rel_in_front_of", "behind": "rel_behind", "between": "rel_between"}
OPPOSITE_PHRASES = {"bigger": "less_bigger", "smaller": "less_smaller", "taller": "less_taller",
                    "shorter": "less_shorter", "wider": "less_wider", "narrower": "less_narrower"}
FAR_PHRASES = {"far_left": "np_far_left", "far_right": "np_far_right"}  # the extreme positions said back
SHAPE_PHRASES = {"box": "shape_box", "round": "shape_bottle", "ball": "shape_ball"}  # the SHAPE feature said back


def shape_noun(replies: Replies, view: SceneObjectView) -> str:
    solid = view.detected.solid
    if solid is None:
        return replies.phrase("shape_unknown")
    if solid.shape == "box":
        return replies.phrase("shape_box")
    if solid.height >= BOTTLE_ASPECT * solid.width:
        return replies.phrase("shape_bottle")
    shapes = load_spatial()
    if shapes["ball_low_pct"] * solid.length <= solid.height * 100 < shapes["round_tall_pct"] * solid.length:
        return replies.phrase("shape_ball")
    return replies.phrase("shape_can")


def object_words(replies: Replies, view: SceneObjectView | None) -> str:
    """'the Tylenol', 'the white bottle', 'the blue box'; 'something' when nothing is known."""
    if view is None:
        return replies.phrase("object_unknown")
    if view.model is not None:
        return replies.phrase("object_named", name=view.model.name)
    color = view.detected.colors.description.split()[0] if view.detected.colors.description else ""
    return replies.phrase("object_seen", color=color, shape=shape_noun(replies, view))


def np_noun(replies: Replies, np: NounPhrase) -> str:
    """The noun a noun phrase used, as a shape: 'box', 'bottle', 'ball'; 'thing' for none."""
    return replies.phrase(SHAPE_PHRASES.get(np.shape or "", "shape_unknown"))


def kind_words(replies: Replies, np: NounPhrase, as_said: bool = False) -> str:
    """What a noun phrase says an object is, without an article: 'white box', 'Tylenol';
    `as_said`: with the shape noun the person used ('white cup'), to ask them back."""
    if np.name or np.dictated:
        return np.name or np.dictated or ""
    noun = np.noun if as_said and np.noun else np_noun(replies, np)
    return " ".join([w for w in (np.size, np.height, np.width, np.color) if w] + [noun])


def noun_phrase_words(replies: Replies, np: NounPhrase) -> str:
    """A noun phrase said back: "any white thing", "any Tylenol", "a white box", "that"."""
    if np.name or np.dictated:
        return replies.phrase("np_named", name=np.name or np.dictated)
    adjectives = " ".join(w for w in (np.size, np.height, np.width, np.quality, np.color) if w)
    noun = np_noun(replies, np)
    if np.position:
        if np.position == "middle":
            return _article(replies.phrase("np_in_middle", adjectives=adjectives, noun=noun))
        if np.position in FAR_PHRASES:
            return _article(replies.phrase(FAR_PHRASES[np.position], adjectives=adjectives, noun=noun))
        return _article(replies.phrase("np_at", adjectives=adjectives, noun=noun, position=np.position))
    if adjectives or np.shape:
        return _article(replies.phrase("np_thing", adjectives=adjectives, noun=noun))
    return replies.phrase("np_that")


def _article(words: str) -> str:
    """'a empty thing' -> 'an empty thing' (the templates say "a"; a quality or colour may start with a vowel)."""
    head, _, rest = words.partition(" ")
    return f"an {rest}" if head == "a" and rest[:1] in ("a", "e", "i", "o", "u") else words

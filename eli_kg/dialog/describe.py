"""An object said back in words, as the person would name it: "the Tylenol", "the white bottle".

A learned name comes first; otherwise its main colour and a shape noun from what the depth
image showed (a box; a cylinder taller than wide is a bottle, else a can; one about as tall
as wide a ball, by the thresholds rules/measures.lp names shapes with, data/spatial.toml).
"""

from __future__ import annotations

from eli_kg.reasoning.spatial import load_spatial
from eli_kg.scene_bridge import SceneObjectView

BOTTLE_ASPECT = 1.3  # a cylinder this many times taller than wide is a bottle


def shape_noun(view: SceneObjectView) -> str:
    solid = view.detected.solid
    if solid is None:
        return "thing"
    if solid.shape == "box":
        return "box"
    if solid.height >= BOTTLE_ASPECT * solid.width:
        return "bottle"
    shapes = load_spatial()
    if solid.height * 100 < shapes["round_tall_pct"] * solid.length and \
            solid.height * 100 >= shapes["ball_low_pct"] * solid.length:
        return "ball"
    return "can"


def object_words(view: SceneObjectView | None) -> str:
    """'the Tylenol', 'the white bottle', 'the blue box'; 'something' when nothing is known."""
    if view is None:
        return "something"
    if view.model is not None:
        return f"the {view.model.name}"
    color = view.detected.colors.description.split()[0] if view.detected.colors.description else ""
    return " ".join(w for w in ("the", color, shape_noun(view)) if w)

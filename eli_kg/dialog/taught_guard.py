"""The taught prohibitions as a check right before the arm touches an object, whatever led to
it (a learned verb's step, "yes" to the supervisor's offer): the same rules as the decision,
for the commands whose routine is about to run. Like the supervisor's vetting, an extra
check, never a way around it."""

from __future__ import annotations

from rdflib import URIRef

from eli_kg.dialog.context import Services
from eli_kg.taught.because import rule_iri
from eli_kg.taught.store import RuleStore
from eli_kg.taught.rule import TaughtRule

TAUGHT_REFUSAL = "taught"  # an ActionRecord's reason prefix: taught:<rule IRI> (a graded rule: asked about)


def touching_commands(services: Services, routine: str) -> set[str]:
    """The commands that run this routine, but for the pointing gesture (it touches nothing)."""
    pointing = services.commands.pointing.name
    return {name for name, spec in services.commands.commands.items()
            if spec.routine == routine and name != pointing}


def forbidding_rule(services: Services, routine: str, target: URIRef | None,
                    utterance: URIRef | None = None) -> TaughtRule | None:
    """The latest taught prohibition that holds back running `routine` on `target`, if one does:
    an absolute one ("never"), or a graded one ("usually don't") not set aside for `utterance`."""
    if target is None:
        return None
    doing = touching_commands(services, routine)
    taught = services.facts.taught.atoms_for(doing) if doing else []
    if not taught:
        return None
    facts = services.facts.build(None, ())
    constant = next((c for c, iri in facts.objects.items() if iri == target), None)
    if constant is None:
        return None
    shown = services.reasoner.solve("\n".join([*facts.atoms, *taught, *services.facts.taught.overridden(utterance)])).shown
    held = {s.name for s in shown if s.name in ("forbidden", "cautioned") and s.arguments[0].name == constant}
    if not held:
        return None
    fired = {rule_iri(s.arguments[0].name) for s in shown if s.name == "fired" and s.arguments[1].name == constant}
    rules = [r for r in RuleStore(services.memory).rules() if r.iri in fired and r.kind.value == "forbid"
             and (r.absolute or "forbidden" not in held)]
    return max(rules, key=lambda r: r.order, default=None)

"""The reasoner: facts drawn from memory by SPARQL, decided by the clingo programs in rules/."""

from eli_kg.clingo_runner import RulesError
from eli_kg.reasoning.decide import Decision, DecisionKind, Reasoner
from eli_kg.reasoning.rulebook import RuleBook

__all__ = ["Decision", "DecisionKind", "Reasoner", "RuleBook", "RulesError"]

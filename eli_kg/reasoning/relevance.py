"""Leave out the rules that cannot fire on a turn's facts before grounding.

Most of the dialog rules are about what a request may ask (relations, comparisons, grades,
yes/no questions, taught rules): a request that asks none of it still paid for grounding
them all, every decision (issue 20's rules tripled the program). A rule whose positive body
has an atom nothing can make true never fires, so leaving it out changes no answer; the
atoms it would have derived are false either way (the files declare them #defined).

"Can be made true" is judged per predicate name and first argument ("want(relation,_)" is
not "want(color,_)"), from the facts and, to a fixpoint, from the heads of the rules that
stay. The judgement only over-approximates (arity is ignored, an argument that is not a
constant stands for all), so a rule that might fire is always kept. A program with a
statement this cannot read (a choice, a disjunction, a pool in a head) is kept whole.
Comments, which clingo's parser hands over as statements, are left out too.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

import clingo
from clingo import ast

from eli_kg.clingo_runner import Program, RuleSubset, RuleText

Signature = tuple[str, str | None]  # predicate name, first argument if a constant (None: any)

# a fact's predicate and its first argument when that is a constant or a number. Every word
# is read as one (also arguments, words in strings, and the atoms of rules the facts carry,
# rules/taught.lp's compiled rules): more than is there only keeps more rules.
_FACT = re.compile(r"(?<![A-Za-z0-9_'])([a-z_][A-Za-z0-9_']*)(?:\(\s*(-?\d+|[a-z_][A-Za-z0-9_']*)?\s*([,)])?)?")
_CACHE_LIMIT = 256  # the facts' signatures repeat turn after turn: a few kinds of request per table


@dataclass(frozen=True)
class _Rule:
    index: int  # in its program's statements
    heads: tuple[Signature, ...]
    needs: tuple[Signature, ...]  # positive body atoms, outside aggregates and conditions


@dataclass(frozen=True)
class _Program:
    source: RuleText
    statements: tuple[ast.AST, ...]
    rules: tuple[_Rule, ...]
    kept: tuple[int, ...]  # statements that are no rules (#show, #defined, #const ...): always kept


class Relevance:
    """The live part of each program for a set of facts, cached by the facts' signatures."""

    def __init__(self) -> None:
        self._programs: tuple[RuleText, ...] = ()  # the programs analysed (kept, so their ids stay theirs)
        self._analysed: tuple[_Program, ...] | None = None
        self._cache: dict[frozenset[Signature], tuple[Program, ...]] = {}

    def live(self, programs: Sequence[RuleText], facts: str) -> tuple[Program, ...]:
        """`programs` less the rules that cannot fire on `facts` (each program as a RuleSubset)."""
        if len(programs) != len(self._programs) or any(a is not b for a, b in zip(programs, self._programs)):
            self._programs = tuple(programs)  # a rules file was edited and reloaded: read them again
            self._analysed = _analysed(programs)
            self._cache.clear()
        if self._analysed is None:
            return tuple(programs)
        signatures = fact_signatures(facts)
        cached = self._cache.get(signatures)
        if cached is None:
            if len(self._cache) >= _CACHE_LIMIT:
                self._cache.clear()
            cached = self._cache[signatures] = _prune(self._analysed, signatures)
        return cached


def fact_signatures(facts: str) -> frozenset[Signature]:
    """Each fact's (name, first argument); an argument that is not a constant is None."""
    found: set[Signature] = set()
    for match in _FACT.finditer(facts):
        name, first, after = match.groups()
        found.add((name, first if first is not None and after is not None else None))
    return frozenset(found)


def _prune(programs: tuple[_Program, ...], facts: frozenset[Signature]) -> tuple[Program, ...]:
    derivable = set(facts)
    names = {name for name, _ in facts}
    anything = {name for name, first in facts if first is None}  # some fact of that name has any first argument
    live: set[tuple[int, int]] = set()
    changed = True
    while changed:
        changed = False
        for p, program in enumerate(programs):
            for rule in program.rules:
                if (p, rule.index) in live:
                    continue
                if all(_may_hold(need, derivable, names, anything) for need in rule.needs):
                    live.add((p, rule.index))
                    changed = True
                    for head in rule.heads:
                        derivable.add(head)
                        names.add(head[0])
                        if head[1] is None:
                            anything.add(head[0])
    subsets: list[Program] = []
    for p, program in enumerate(programs):
        chosen = sorted(set(program.kept) | {index for q, index in live if q == p})
        subsets.append(RuleSubset(program.source, tuple(program.statements[i] for i in chosen)))
    return tuple(subsets)


def _may_hold(need: Signature, derivable: set[Signature], names: set[str], anything: set[str]) -> bool:
    name, first = need
    if first is None:
        return name in names
    return (name, first) in derivable or name in anything


def _analysed(programs: Sequence[RuleText]) -> tuple[_Program, ...] | None:
    """Each program's rules as heads and needs; None if any statement cannot be read so."""
    result: list[_Program] = []
    for program in programs:
        statements, _errors = program.parsed
        if statements is None:
            return None
        rules: list[_Rule] = []
        kept: list[int] = []
        for index, statement in enumerate(statements):
            if statement.ast_type == ast.ASTType.Comment:
                continue  # clingo hands comments over as statements; they ground to nothing
            if statement.ast_type != ast.ASTType.Rule:
                if statement.ast_type not in _HARMLESS:
                    return None  # e.g. #external, #minimize, theory parts: keep everything
                kept.append(index)
                continue
            heads = _heads(statement.head)
            if heads is None:
                return None
            rules.append(_Rule(index, heads, tuple(_needs(statement.body))))
        result.append(_Program(program, statements, tuple(rules), tuple(kept)))
    return tuple(result)


_HARMLESS = frozenset({ast.ASTType.Program, ast.ASTType.ShowSignature, ast.ASTType.ShowTerm, ast.ASTType.Defined,
                       ast.ASTType.Definition})


def _heads(head: ast.AST) -> tuple[Signature, ...] | None:
    if head.ast_type != ast.ASTType.Literal:
        return None  # choice, disjunction, head aggregate
    atom = head.atom
    if atom.ast_type == ast.ASTType.BooleanConstant:
        return ()  # an integrity constraint derives nothing
    if atom.ast_type != ast.ASTType.SymbolicAtom or head.sign != ast.Sign.NoSign:
        return None
    signature = _signature(atom.symbol)
    return (signature,) if signature is not None else None


def _needs(body: Sequence[ast.AST]) -> list[Signature]:
    needs: list[Signature] = []
    for literal in body:
        if literal.ast_type != ast.ASTType.Literal or literal.sign != ast.Sign.NoSign:
            continue  # negation, aggregates, conditional literals: they do not gate the rule
        if literal.atom.ast_type != ast.ASTType.SymbolicAtom:
            continue  # comparisons
        signature = _signature(literal.atom.symbol)
        if signature is not None:
            needs.append(signature)
    return needs


def _signature(term: ast.AST) -> Signature | None:
    """(name, first argument if a constant) of an atom's term; None if it is not a plain atom."""
    if term.ast_type == ast.ASTType.SymbolicTerm:
        symbol = term.symbol
        if symbol.type is clingo.SymbolType.Function and not symbol.arguments and symbol.name:
            return symbol.name, None
        return None
    if term.ast_type != ast.ASTType.Function or not term.name or term.external:
        return None
    if not term.arguments:
        return term.name, None
    return term.name, _constant(term.arguments[0])


def _constant(term: ast.AST) -> str | None:
    if term.ast_type == ast.ASTType.SymbolicTerm:
        symbol = term.symbol
        if symbol.type is clingo.SymbolType.Number:
            return str(symbol.number)
        if symbol.type is clingo.SymbolType.Function and not symbol.arguments and symbol.name:
            return str(symbol.name)
        return None
    if term.ast_type == ast.ASTType.Function and not term.arguments and not term.external and term.name:
        return str(term.name)
    return None

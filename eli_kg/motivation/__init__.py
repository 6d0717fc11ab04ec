"""Motivation (issue 17; the paper's section 4): <S, E, A> triples, desires, own-accord offers.

graph.py (the motivation graph as RDF), settings.py (data/motivation.toml: I(E)), rules.py
(rules/motivation.lp), initiative.py (the registry of initiative sources), engine.py (the
session's engine and its own-accord turn), answers.py (yes / no to an own offer),
talk.py (why are you asking, what do you expect, off / on, thanks).
"""

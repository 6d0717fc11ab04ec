"""Motivation (issue 17; the paper's section 4): <S, E, A> triples, desires, initiative sources.

graph.py (the motivation graph as RDF), settings.py (data/motivation.toml: I(E)), rules.py
(rules/motivation.lp), initiative.py (the registry of initiative sources). What builds on
the dialog lives there: eli_kg/dialog/own_accord.py (the session's engine and its
own-accord turn), dialog/handlers/own_offer.py (yes / no to an own offer), dialog/handlers/motive.py
(why are you asking, what do you expect, off / on, thanks). This package imports no dialog.
"""

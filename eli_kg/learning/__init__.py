"""Learning by being told: new nouns (names with visual models) and new verbs (procedures)."""

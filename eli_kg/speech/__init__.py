"""Speech in and out: recognition constrained by the live grammar, spoken replies."""

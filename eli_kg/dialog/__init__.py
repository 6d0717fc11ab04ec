"""The dialog manager: one `Agent.turn(utterance) -> TurnRecord` per utterance."""

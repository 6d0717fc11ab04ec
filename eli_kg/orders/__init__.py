"""Standing orders (issue 22 item 3): conditions the robot waits for and what it then does."""

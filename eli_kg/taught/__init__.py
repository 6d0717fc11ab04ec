"""Rules taught by talk (issue 21 item 2) and why each decision was made (item 4)."""

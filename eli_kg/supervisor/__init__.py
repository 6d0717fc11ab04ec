"""The supervisor (paper Sec. 3.3): vets every proposed action against medical knowledge.

Robots talk to it with `client.SupervisorClient`; `local.start_local_supervisor` runs one
in-process; `eli supervisor serve` runs it as a service. See `protocol` for the messages.
"""

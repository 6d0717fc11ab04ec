"""The robot's body: the pybullet world, the arm, and its routines (no RDF, no language)."""

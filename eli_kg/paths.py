"""Where the project's data folders are: grammar, rules, ontology, scenes, transcripts.

They live beside the Python packages in the source tree (the project is installed
editable); ELI_HOME points elsewhere for a relocated copy of the data folders.
"""

from __future__ import annotations

import os
from pathlib import Path

PROJECT_ROOT = Path(os.environ.get("ELI_HOME", Path(__file__).resolve().parent.parent))
GRAMMAR_DIR = PROJECT_ROOT / "grammar"
RULES_DIR = PROJECT_ROOT / "rules"
ONTOLOGY_DIR = PROJECT_ROOT / "ontology"
DATA_DIR = PROJECT_ROOT / "data"
SCENES_DIR = DATA_DIR / "scenes"
TRANSCRIPTS_DIR = DATA_DIR / "transcripts"
LIFELOG_DIR = DATA_DIR / "lifelog"
TEMPLATES_DIR = DATA_DIR / "templates"

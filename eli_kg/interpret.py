"""Interpretation: a slot frame becomes a typed request, and the request becomes triples.

The paper's slot-value frame (Fig. 10) is turned into what is *asked* (a query pattern
over the scene: colour, position, size, name, "it", "this", "the other one") and what is
*asserted* (a name, a procedure boundary). Both are written to the dialog graph as the
utterance's triples, and the reasoner reads them back from there.
"""

from __future__ import annotations

import enum
from collections.abc import Mapping
from dataclasses import dataclass, field, replace

from rdflib import BNode, Literal, URIRef
from rdflib.term import Node
from rdflib.namespace import PROV, RDF

from eli_kg.language.slots import LANDMARK_SLOTS, SCOPE_SEPARATOR, scoped
from eli_kg.learning.knowledge_vocab import KNOW
from eli_kg.learning.taught_vocab import TAUGHT
from eli_kg.vocab import ELI


PLACE_COMMAND = "hand_place"  # what a PLACE request needs of its object (data/commands.toml)


class RequestKind(enum.Enum):
    """What the user wants done with this utterance."""

    COMMAND = "command"  # a built-in verb: grab, point at, give, extend, ...
    QUERY = "query"  # what colour, what is, how many, where
    FACT = "fact"  # naming an object: "that is aspirin"
    ANSWER = "answer"  # yes / no / the other one, to a pending question
    LEARNED_VERB = "learned_verb"  # a verb taught earlier (ACT-0, ACT-1)
    UNKNOWN_VERB = "unknown_verb"  # a verb never taught: opens a procedure
    TEACH_OPEN = "teach_open"  # "let me show you how to nudge something"
    TEACH_FINISH = "teach_finish"  # "that is how you poke something"
    CORRECT = "correct"  # "offering means aspirin"
    KIND = "kind"  # what a named item is: "Excedrin is a kind of aspirin", "it is a medicine"
    RELATED = "related"  # what stands in a relation: "what is next to the Tylenol?"
    VERIFY = "verify"  # a yes/no relation or comparison: "is the blue block next to the cup?"
    WHICH = "which"  # which of two compares: "which is bigger, the red one or the blue one?"
    QUESTION = "question"  # yes/no, "what do you see", "which ...", plural questions (issue 20)
    HELP = "help"  # "what can you do?", "help"
    TELL = "tell"  # a fact told (issue 21): "the blue cup is Anna's", "Anna is my daughter", "... are for the morning"
    KNOW_QUESTION = "know_question"  # "whose cup is this?", "what are the red pills for?", "who is Anna?", "what is Advil?"
    AMEND = "amend"  # "no, that is the fish oil", "no, that's not the Tylenol", "Tums has to be yellow"
    FORGET = "forget"  # "forget what Tums looks like", "forget how to poke"
    UNDO = "undo"  # "that's wrong": the last lesson is undone
    PLACE = "place"  # "put it down", "put the red block next to the blue one", "put it back"
    TAUGHT_RULE = "taught_rule"  # "never give me the aspirin", "if something is a cup, it is fragile"
    WHY = "why"  # "why did you do that?", "why not?", "how do you know it's Tylenol?"
    STOP = "stop"
    # procedures by talk (issue 22, grammar/procedures.grammar)
    SEQUENCE = "sequence"  # "grab the red thing and then give me the Tylenol", "point at each bottle"
    DEFINE = "define"  # "to knock on something, point at it and then extend your hand twice"
    ADD_STEP = "add_step"  # "add: say done at the end"
    MEANING = "meaning"  # "what does poke mean?"
    UNDO_CHANGE = "undo_change"  # "undo that change"
    INSTEAD = "instead"  # "no, point at it instead", right after an action
    SAY = "say"  # a step: "say done"
    MOTIVE = "motive"  # about the robot's own offers: "why are you asking?", "thank you" (issue 17)
    STANDING = "standing"  # standing orders (issue 22 item 3): "if you see the Tylenol, tell me", "stop waiting"


@dataclass(frozen=True)
class NounPhrase:
    """Which object the user means, as the words describe it."""

    color: str | None = None
    position: str | None = None
    size: str | None = None
    name: str | None = None  # a learned name (NAME slot, lexicon spelling)
    dictated: str | None = None  # an unknown word in noun position (DICT slot)
    pronoun: bool = False  # "it"
    pointing: bool = False  # "this", "that"
    other: bool = False  # "the other one"
    yes: bool = False  # "yes", "this one": the robot's suggestion
    shape: str | None = None  # box | round | ball (SHAPE slot: "block", "bottle", "ball")
    height: str | None = None  # tall | short
    width: str | None = None  # wide | narrow
    most: str | None = None  # a colour: "the reddest thing" (MOST slot most_red)
    closest: str | None = None  # me | you: "the bottle closest to me"
    relation: str | None = None  # next_to, left_of, right_of, in_front_of, behind, between
    landmarks: tuple["NounPhrase", ...] = ()  # what the relation is to (LANDMARK, LANDMARK2)
    quality: str | None = None  # a taught quality said as an adjective: "the glass things" (HASQUALITY)
    owner: str | None = None  # whose: "me" ("my cup") or a person's name ("Anna's cup")
    # the shape noun as said ("cup" for shape round), for asking back in the person's word; it
    # does not change which object is meant, so two noun phrases differing only in it are equal
    noun: str | None = field(default=None, compare=False)

    @property
    def is_empty(self) -> bool:
        return self == NounPhrase()


@dataclass(frozen=True)
class Request:
    """One utterance's meaning, ready for the reasoner and the dialog manager."""

    kind: RequestKind
    noun_phrase: NounPhrase
    command: str | None = None  # hand_grab, hand_indicate, ...
    query: str | None = None  # what_color, what_is, how_many, where
    verb: str | None = None  # learned or unknown verb word
    answer: str | None = None  # yes | no
    asserted_name: str | None = None  # the name a FACT or CORRECT gives
    takes_object: bool = False  # a verb being taught with "something" (Fig. 11's <arg>)
    misheard: str | None = None  # CORRECT: the word that was heard instead
    kind_word: str | None = None  # KIND: the kind said, "a kind of aspirin"
    medicine: bool | None = None  # KIND: "it is a medicine" (True) / "it is not a medicine" (False)
    compare: str | None = None  # VERIFY/WHICH: bigger, smaller, taller, shorter, wider, narrower
    relation: str | None = None  # VERIFY: the relation asked about (its landmarks: the noun phrase's)
    number: int | None = None  # QUESTION: the number asked about, "are there two white things?"
    check: str | None = None  # QUESTION: the property a yes/no asks about one object ("big", "red")
    placement: str | None = None  # PLACE: down, back, left, right, nearer, further, next_to, left_of, ...
    landmark: NounPhrase | None = None  # PLACE: the object a relation is about ("next to the blue one")
    rule: str | None = None  # TAUGHT_RULE: forbid | permit | property | forget (grammar/taught_rules.grammar)
    grade: str | None = None  # TAUGHT_RULE: never, usually_not (FORBID) or always, usually ... (GRADE)
    quality: str | None = None  # TAUGHT_RULE: the quality a general rule gives ("fragile")
    why: str | None = None  # WHY: why_did | why_that | why_not | why_ask | how_know
    owner: str | None = None  # TELL: whose the thing is ("me" or a person's name)
    person: str | None = None  # TELL / KNOW_QUESTION: a person named ("Anna is my daughter", "who is Anna?")
    kinship: str | None = None  # TELL: how the person is related to the speaker ("daughter")
    purpose: str | None = None  # TELL: what the thing is for ("the morning")
    amend: str | None = None  # AMEND: rename | not_view | condition
    forget: str | None = None  # FORGET: look | verb
    remembered: bool = False  # "remember that ...": said as a fact to keep
    steps: tuple["StepRequest", ...] = ()  # SEQUENCE, DEFINE, ADD_STEP, INSTEAD: in order, repeats unrolled;
    # STANDING on_point | wait_point: the commands done to "it" after the first ("... and give it to me")
    unbounded: bool = False  # a repetition without end ("forever"): refused
    at_start: bool = False  # ADD_STEP: "at the start" (else at the end)
    words: str | None = None  # SAY: the words to say
    motive: str | None = None  # MOTIVE: why_asking, expect_want, offers_off, offers_on, thanks_helpful, thanks
    feedback: str | None = None  # ANSWER: what followed "no" to an offer (not_again, thanks)
    standing: str | None = None  # STANDING: watch_for | remind_at | waiting_for | stop_waiting | forget_order
    hour: str | None = None  # STANDING remind_at: the hour said ("nine")
    task: str | None = None  # STANDING remind_at: what to remind of, as said ("take my pills"); on_point: what to do
    pointed: str | None = None  # STANDING on_point | wait_point: what to do to the object pointed at (POINTED)
    pointed_at: str | None = None  # ... what the gesture must pick out, as said ("a bottle"; the noun phrase's slots)


@dataclass(frozen=True)
class StepRequest:
    """One step of a sequence or definition: a request as if said alone, perhaps done to each of
    several objects in turn (`over`: what they are, `order`: left_to_right | right_to_left)."""

    request: Request
    over: NounPhrase | None = None
    order: str = "left_to_right"
    text: str = ""  # the step's words as said, for "I stopped at ..."
    slots: tuple[tuple[str, str], ...] = ()  # the step's own slots, kept with its utterance


_NUMBERS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6}  # grammar/questions.grammar NUMBER
# Slots that make an utterance a question beyond the paper's (grammar/questions.grammar), and
# the query each is; plural QUERY values are questions about every object that fits.
_QUESTIONS = {"EXISTS": "exists", "CHECK": "check", "SCENE": "scene", "WHICH": "which"}
PLURAL_QUERIES = ("what_colors", "what_are")


_ANSWERS = {"yes": "yes", "no": "no", "this_one": "yes"}


_ME = ("my", "mine", "me", "my own")


def owner_of(words: str | None) -> str | None:
    """Whose, as said: 'me' for my/mine, else the name without its "'s" ("Anna's" -> "Anna")."""
    if words is None:
        return None
    said = " ".join(words.split())
    if said.casefold() in _ME:
        return "me"
    for ending in ("'s", "\u2019s", "s'", "'"):
        if said.casefold().endswith(ending) and len(said) > len(ending):
            return said[: -len(ending)]
    return said


def is_possessive(word: str) -> bool:
    """A possessive said where a name could go ("Anna's", "mine"): never a name."""
    folded = word.casefold()
    return folded == "mine" or (" " not in folded and folded.endswith(("'s", "\u2019s")) and len(folded) > 2)


def noun_phrase(slots: Mapping[str, str], relation: bool = True) -> NounPhrase:
    """One noun phrase's slots -> NounPhrase; a landmark's own slots come from `scoped`.
    Without `relation` the RELATION slot is left out (a yes/no question asks about it)."""
    landmarks = tuple(noun_phrase(scoped(slots, name)) for name in LANDMARK_SLOTS if name in slots)
    most = slots.get("MOST")
    return NounPhrase(
        color=slots.get("COLOR"),
        position=slots.get("POSITION"),
        size=slots.get("SIZE"),
        name=slots.get("NAME"),
        dictated=slots.get("DICT"),
        pronoun="PRON" in slots,
        pointing="POINT" in slots,
        other=slots.get("REF") == "other",
        shape=slots.get("SHAPE"),
        height=slots.get("HEIGHT"),
        width=slots.get("WIDTH"),
        most=most.removeprefix("most_") if most else None,
        closest=slots.get("CLOSEST"),
        relation=slots.get("RELATION") if relation else None,
        landmarks=landmarks,
        owner=owner_of(slots.get("OWNED_BY")),
        quality=slots.get("HASQUALITY"),
    )


def with_nouns(request: Request, nouns: Mapping[str, str]) -> Request:
    """The request with each noun phrase's shape noun as said (ParseResult.nouns: SHAPE,
    LANDMARK-SHAPE, LANDMARK-LANDMARK-SHAPE ...); the meaning is unchanged."""
    if not nouns:
        return request
    landmark = _said(request.landmark, nouns, "LANDMARK" + SCOPE_SEPARATOR) if request.landmark else None
    return replace(request, noun_phrase=_said(request.noun_phrase, nouns, ""), landmark=landmark)


def _said(np: NounPhrase, nouns: Mapping[str, str], scope: str) -> NounPhrase:
    landmarks = tuple(_said(lm, nouns, f"{scope}{name}{SCOPE_SEPARATOR}")
                      for lm, name in zip(np.landmarks, LANDMARK_SLOTS))
    return replace(np, noun=nouns.get(scope + "SHAPE") if np.shape else None, landmarks=landmarks)


def request_from_slots(slots: Mapping[str, str]) -> Request:
    """The paper's slot frame -> Request; slot names follow grammar/*.grammar."""
    taught = _taught_rule(slots)
    if taught is not None:
        return taught
    procedure = _procedure_request(slots)
    if procedure is not None:
        return procedure
    if "VERIFY" in slots or "COMPARE" in slots:
        return _spatial_question(slots)
    if "STANDING" in slots:
        return Request(RequestKind.STANDING, noun_phrase(slots), standing=slots["STANDING"], hour=slots.get("HOUR"),
                       task=slots.get("TASK") or slots.get("DOING"), pointed=slots.get("POINTED"), command=slots.get("CMD"),
                       pointed_at=slots.get("POINTED_AT"), steps=_then_steps(slots))
    if "MOTIVE" in slots:
        return Request(RequestKind.MOTIVE, NounPhrase(), motive=slots["MOTIVE"])
    if "RELATED" in slots:
        return Request(RequestKind.RELATED, noun_phrase(slots), query=slots["RELATED"])
    knowledge = _knowledge_request(slots)
    if knowledge is not None:
        return knowledge
    naming = "FACT" in slots or "CORRECT" in slots  # the name is asserted, not looked for
    np = replace(noun_phrase(slots), name=None if naming else slots.get("NAME"),
                 dictated=None if naming else slots.get("DICT"),
                 yes=_ANSWERS.get(slots.get("ANSWER", ""), "") == "yes" and "REF" not in slots)
    if "SUBJECT" in slots:
        subject = NounPhrase(pronoun="PRON" in slots, pointing="POINT" in slots)
        medicine = None if "MEDICINE" not in slots else slots["MEDICINE"] == "is_medicine"
        return Request(RequestKind.KIND, subject, kind_word=slots.get("KIND"), medicine=medicine,
                       asserted_name=None if subject.pronoun or subject.pointing else slots["SUBJECT"])
    if "CORRECT" in slots:
        return Request(RequestKind.CORRECT, NounPhrase(), asserted_name=slots.get("DICT"),
                       misheard=slots.get("NAME"))
    if "FACT" in slots:
        return Request(RequestKind.FACT, np, asserted_name=slots.get("NAMED") or slots.get("DICT2") or slots.get("NAME")
                       or slots.get("DICT"))
    if "ANSWER" in slots:
        return Request(RequestKind.ANSWER, np, answer=_ANSWERS.get(slots["ANSWER"], slots["ANSWER"]),
                       feedback=slots.get("FEEDBACK"))
    if "FINISH" in slots:
        return Request(RequestKind.TEACH_FINISH, np, verb=_verb(slots), takes_object="ARG" in slots)
    if "NEW-ACT" in slots:
        return Request(RequestKind.TEACH_OPEN, np, verb=_verb(slots), takes_object="ARG" in slots)
    if slots.get("CMD") == "stop":
        return Request(RequestKind.STOP, np, command="stop")
    if "PUT" in slots and "PLACE" in slots:
        # the landmark is the place's, not part of what the object is (no relation narrows it)
        landmark = noun_phrase(scoped(slots, "LANDMARK")) if "LANDMARK" in slots else None
        return Request(RequestKind.PLACE, replace(np, landmarks=()), command=PLACE_COMMAND,
                       placement=slots["PLACE"], landmark=landmark)
    if "CMD" in slots:
        return Request(RequestKind.COMMAND, np, command=slots["CMD"])
    if "HELP" in slots:
        return Request(RequestKind.HELP, np)
    question = next((query for slot, query in _QUESTIONS.items() if slot in slots), None)
    if question == "check" and slots.get("PROPERTY") == "on_table":
        question = "exists"  # "is the Tylenol on the table?" is whether it is seen at all
    if question is not None or slots.get("QUERY") in PLURAL_QUERIES:
        return Request(RequestKind.QUESTION, np, query=question or slots["QUERY"], number=_NUMBERS.get(slots.get("NUMBER", "")),
                       check=slots.get("PROPERTY") if question == "check" else None)
    if "QUERY" in slots:
        return Request(RequestKind.QUERY, np, query=slots["QUERY"])
    if "ACT-1" in slots or "ACT-0" in slots:
        return Request(RequestKind.LEARNED_VERB, np, verb=_verb(slots))
    if "VERB" in slots:
        return Request(RequestKind.UNKNOWN_VERB, np, verb=slots["VERB"])
    if not np.is_empty:  # a bare noun phrase, e.g. "this one" said as an answer
        return Request(RequestKind.ANSWER, np, answer="yes" if np.pointing or np.yes else None)
    raise ValueError(f"no request in slots {dict(slots)}")


_AMENDS = {"RENAME": "rename", "NOT_VIEW": "not_view", "CONDITION": "condition"}


def _knowledge_request(slots: Mapping[str, str]) -> Request | None:
    """Facts, questions, corrections and forgetting of grammar/knowledge.grammar (issue 21); also
    a naming whose name is a possessive ("the blue cup is Anna's" is whose it is, not a name) and
    a name said to be something ("the Tylenol is a pain reliever" is what kind it is)."""
    remembered = "REMEMBER" in slots
    np = replace(noun_phrase(slots), name=slots.get("NAME"), dictated=slots.get("DICT"))
    if "UNDO" in slots:
        return Request(RequestKind.UNDO, NounPhrase())
    if "FORGET" in slots:
        verb = _verb(slots)
        return Request(RequestKind.FORGET, NounPhrase(name=slots.get("NAME")), verb=verb,
                       forget="verb" if verb else "look")
    amend = next((kind for slot, kind in _AMENDS.items() if slot in slots), None)
    if amend is not None:
        said = slots.get("NAME") if amend != "rename" else slots.get("NAME") or slots.get("DICT")
        if amend == "condition":
            named = slots.get("NAME") or slots.get("DICT")
            return Request(RequestKind.AMEND, NounPhrase(name=named, color=slots.get("COLOR")),
                           amend=amend, asserted_name=named)
        return Request(RequestKind.AMEND, NounPhrase(), amend=amend, asserted_name=said)
    if "WHOSE" in slots or "FOR_WHAT" in slots or "WHO" in slots:
        query = "whose" if "WHOSE" in slots else "what_for" if "FOR_WHAT" in slots else "who"
        return Request(RequestKind.KNOW_QUESTION, np, query=query, person=slots.get("PERSON"))
    if "PERSON" in slots and "KINSHIP" in slots:
        return Request(RequestKind.TELL, NounPhrase(), person=slots["PERSON"], kinship=slots["KINSHIP"],
                       remembered=remembered)
    if "OWNER" in slots or "BELONGS_ME" in slots:
        return Request(RequestKind.TELL, np, owner=owner_of(slots.get("OWNER", "me")), remembered=remembered)
    if "PURPOSE" in slots:
        return Request(RequestKind.TELL, np, purpose=slots["PURPOSE"], remembered=remembered)
    # "the green mug is Anna's": the noun and the possessive both dictated, the possessive second
    asserted = slots.get("DICT2") or slots.get("DICT") if "FACT" in slots and "NAME" not in slots else None
    if "FACT" in slots and "NAME" not in slots and asserted is not None and is_possessive(asserted):
        described = replace(noun_phrase(slots), dictated=slots.get("DICT") if "DICT2" in slots else None)
        return Request(RequestKind.TELL, described, owner=owner_of(asserted), remembered=remembered)
    if slots.get("FACT") == "is" and "NAME" in slots and "DICT" in slots and _only_named(slots):
        # "the Tylenol is a pain reliever": a learned name said to be a kind is a kind, not a new name
        return Request(RequestKind.KIND, NounPhrase(), kind_word=slots["DICT"], asserted_name=slots["NAME"])
    if slots.get("QUERY") == "what_is" and _only_named(slots) and ("NAME" in slots or "DICT" in slots):
        return Request(RequestKind.KNOW_QUESTION, np, query="what_is")
    return None


_NOUN_SLOTS = ("COLOR", "POSITION", "SIZE", "PRON", "POINT", "REF", "SHAPE", "HEIGHT", "WIDTH", "MOST",
               "CLOSEST", "RELATION", "OWNED_BY", *LANDMARK_SLOTS)


def _only_named(slots: Mapping[str, str]) -> bool:
    """The noun phrase is a name alone: "the Tylenol", "Advil"."""
    return not any(slot in slots for slot in _NOUN_SLOTS)
# How many times a REPEAT says (grammar/procedures.grammar); "forever" is None: without end.
REPEATS: dict[str, int | None] = {"once": 1, "twice": 2, "thrice": 3, "four_times": 4, "five_times": 5,
                                  "six_times": 6, "forever": None}
# Slots about the sequence or definition, not about what a step does.
_STEP_MARKERS = ("SEQUENCE", "DO", "JOIN", "REPEAT", "EACH", "SET", "INSTEAD", "UNDONE", "ADD", "ENDS", "DEFINE", "NEWVERB",
                 "SOMETHING", "VERBNAME", "WHETHER", "TOLD")
_TOLD = {"its_color": "what_color", "what_it_is": "what_is"}  # grammar/procedures.grammar TOLD -> the QUERY it asks


def _procedure_request(slots: Mapping[str, str]) -> Request | None:
    """Sequences, definitions and edits (issue 22), or None for any other request."""
    if "DEFINE" in slots:
        steps, unbounded = _steps(slots)
        return Request(RequestKind.DEFINE, NounPhrase(), verb=slots.get("NEWVERB"), takes_object="SOMETHING" in slots,
                       steps=steps, unbounded=unbounded)
    if "SEQUENCE" in slots:
        steps, unbounded = _steps(slots)
        return Request(RequestKind.SEQUENCE, NounPhrase(), steps=steps, unbounded=unbounded)
    if "ADD" in slots and "DO" in slots:
        steps, unbounded = _steps(slots)
        return Request(RequestKind.ADD_STEP, NounPhrase(), verb=slots.get("VERBNAME"),
                       steps=steps, unbounded=unbounded, at_start=slots.get("ENDS") == "at_start")
    if "INSTEAD" in slots and "DO" in slots:
        steps, unbounded = _steps(slots)
        return Request(RequestKind.INSTEAD, NounPhrase(), steps=steps, unbounded=unbounded)
    if "MEANING" in slots:
        return Request(RequestKind.MEANING, NounPhrase(), verb=slots.get("VERBNAME"))
    if "REVERT" in slots:
        return Request(RequestKind.UNDO_CHANGE, NounPhrase())
    if "SAY" in slots:
        return Request(RequestKind.SAY, NounPhrase(), words=slots.get("WORDS"))
    return None


def _then_steps(slots: Mapping[str, str]) -> tuple[StepRequest, ...]:
    """A pointing order's later steps (THEN1, THEN2 ...: grammar/orders.grammar), each a command
    done to "it"."""
    numbered: dict[int, dict[str, str]] = {}
    for name, value in slots.items():
        head, _, rest = name.partition(SCOPE_SEPARATOR)
        if rest and head.startswith("THEN") and head[4:].isdigit():
            numbered.setdefault(int(head[4:]), {})[rest] = value
    steps = []
    for n in sorted(numbered):
        command = numbered[n].get("CMD")
        if command is not None:
            own = (("CMD", command), ("PRON", "it"))
            steps.append(StepRequest(Request(RequestKind.COMMAND, NounPhrase(pronoun=True), command=command),
                                     text=numbered[n].get("THEN_DO", ""), slots=own))
    return tuple(steps)


def _steps(slots: Mapping[str, str]) -> tuple[tuple[StepRequest, ...], bool]:
    """The first step (the utterance's own slots) and the numbered ones after it (STEP1,
    STEP2 ...); "and" groups steps, a REPEAT repeats the group it ends."""
    numbered: dict[int, dict[str, str]] = {}
    first: dict[str, str] = {}
    for name, value in slots.items():
        head, _, rest = name.partition(SCOPE_SEPARATOR)
        if rest and head.startswith("STEP") and head[4:].isdigit():
            numbered.setdefault(int(head[4:]), {})[rest] = value
        else:
            first[name] = value
    said = [first] + [numbered[n] for n in sorted(numbered)]
    flat: list[StepRequest] = []
    group: list[StepRequest] = []
    unbounded = False
    for step_slots in said:
        if group and step_slots.get("JOIN") != "and":
            flat += group
            group = []
        group.append(_step(step_slots, step_slots.get("DO", "")))
        if "REPEAT" in step_slots:
            times = REPEATS.get(step_slots["REPEAT"], 1)
            unbounded = unbounded or times is None
            flat += group * (times or 1)
            group = []
    return tuple(flat + group), unbounded


def _step(slots: Mapping[str, str], text: str) -> StepRequest:
    """One step's slots -> the request it is on its own; "each X": done to "it", X in turn."""
    own = {name: value for name, value in slots.items()
           if name.split(SCOPE_SEPARATOR, 1)[0] not in _STEP_MARKERS}
    if "WHETHER" in slots:  # "tell me if it is a box" asks "is it a box?"
        own["CHECK"] = "is"
    if slots.get("TOLD") in _TOLD:  # "tell me its color" asks "what color is it?"
        own |= {"QUERY": _TOLD[slots["TOLD"]], "PRON": "it"}
    if "SET" not in slots:
        return StepRequest(request_from_slots(own), text=text, slots=tuple(own.items()))
    over = noun_phrase(scoped(slots, "SET"))
    if not any(name in own for name in ("PRON", "POINT")):
        own["PRON"] = "it"
    return StepRequest(request_from_slots(own), over=over, order=slots.get("SET-ORDER", "left_to_right"), text=text,
                       slots=tuple(own.items()))


def _spatial_question(slots: Mapping[str, str]) -> Request:
    """'is A next to B?' (the subject, the relation asked about), 'is it taller than B?',
    'which is bigger, A or B?' (the two compared are the landmarks)."""
    landmarks = tuple(noun_phrase(scoped(slots, name)) for name in LANDMARK_SLOTS if name in slots)
    if "VERIFY" not in slots:
        return Request(RequestKind.WHICH, NounPhrase(landmarks=landmarks), compare=slots["COMPARE"])
    return Request(RequestKind.VERIFY, noun_phrase(slots, relation=False), compare=slots.get("COMPARE"),
                   relation=None if "COMPARE" in slots else slots.get("RELATION"))


def _taught_rule(slots: Mapping[str, str]) -> Request | None:
    """A rule said in words, or a question why (grammar/taught_rules.grammar); None for anything else."""
    np = noun_phrase(slots)
    if "QUALITY" in slots and ("CHECK" in slots or "WHICH" in slots or "WHAT_HAS" in slots):
        return _quality_question(slots, np)
    if "WHY" in slots:
        return Request(RequestKind.WHY, NounPhrase(), why=slots["WHY"])
    if "HOWKNOW" in slots:  # the noun phrase keeps its own name ("Excedrin"); the name asked about is CLAIM
        about = np if not np.is_empty else NounPhrase(pronoun=True)  # "how do you know it's Tylenol?"
        return Request(RequestKind.WHY, about, why="how_know", asserted_name=slots.get("CLAIM"))
    if "FORGETRULE" in slots:
        return Request(RequestKind.TAUGHT_RULE, NounPhrase(), rule="forget")
    if "FORBID" in slots or "PERMIT" in slots:
        return Request(RequestKind.TAUGHT_RULE, np, command=slots.get("CMD"),
                       rule="forbid" if "FORBID" in slots else "permit", grade=slots.get("FORBID"))
    if "QUALITY" in slots:
        return Request(RequestKind.TAUGHT_RULE, np, rule="property", grade=slots.get("GRADE"),
                       quality=slots["QUALITY"])
    return None


def _quality_question(slots: Mapping[str, str], np: NounPhrase) -> Request:
    """'Is the cup fragile?' asks what the taught rules say of one object (`quality`); 'which
    things are fragile?' / 'what is fragile?' are about every object the rules make so."""
    quality = slots["QUALITY"]
    if "CHECK" in slots:
        return Request(RequestKind.QUESTION, np, query="check", quality=quality)
    return Request(RequestKind.QUESTION, replace(np, quality=quality), query="which")


def _verb(slots: Mapping[str, str]) -> str | None:
    return slots.get("ACT-1") or slots.get("ACT-0") or slots.get("VERB")


def landmark_iri(utterance: URIRef) -> URIRef:
    """The IRI of an utterance's second noun phrase (its landmark), asked for on its own."""
    return URIRef(f"{utterance}/landmark")


def utterance_triples(utterance: URIRef, text: str, heard: str, slots: Mapping[str, str],
                      request: Request, at: Literal) -> list[tuple[Node, Node, Node]]:
    """The utterance as RDF: its words, slots, query pattern (asks) and assertion."""
    triples: list[tuple[Node, Node, Node]] = [
        (utterance, RDF.type, ELI.Utterance),
        (utterance, ELI.text, Literal(text)),
        (utterance, ELI.heard, Literal(heard)),
        (utterance, PROV.generatedAtTime, at),
        (utterance, ELI.requestKind, Literal(request.kind.value)),
    ]
    for name, value in slots.items():
        slot = BNode()
        triples += [(utterance, ELI.slot, slot), (slot, ELI.slotName, Literal(name)),
                    (slot, ELI.slotValue, Literal(value))]
    asks = BNode()
    triples.append((utterance, ELI.asks, asks))
    triples += pattern_triples(asks, request.noun_phrase)
    if request.landmark is not None:
        # the landmark is asked for as a query of its own, so the reference rules resolve it alike
        landmark, landmark_asks = landmark_iri(utterance), BNode()
        triples += [(utterance, ELI.placedAgainst, landmark), (landmark, ELI.asks, landmark_asks),
                    *pattern_triples(landmark_asks, request.landmark)]
    for prop, said in ((ELI.command, request.command), (ELI.query, request.query),
                       (ELI.verbText, request.verb), (ELI.wantCheck, request.check)):
        if said:
            triples.append((asks, prop, Literal(said)))
    if request.number is not None:
        triples.append((asks, ELI.wantNumber, Literal(request.number)))
    if request.kind is RequestKind.QUESTION and request.quality:  # "is the cup fragile?"
        triples.append((asks, TAUGHT.askedQuality, Literal(request.quality)))
    if request.relation:
        triples.append((asks, ELI.askedRelation, Literal(request.relation)))
    if request.asserted_name:
        asserts = BNode()
        triples += [(utterance, ELI.asserts, asserts), (asserts, ELI.assertsName, Literal(request.asserted_name))]
    return triples


def pattern_triples(node: BNode, np: NounPhrase) -> list[tuple[Node, Node, Node]]:
    """A noun phrase as a query pattern: its want* values, and each landmark as a pattern of its own."""
    triples: list[tuple[Node, Node, Node]] = []
    for prop, value in ((ELI.wantColor, np.color), (ELI.wantPosition, np.position),
                        (ELI.wantSize, np.size), (ELI.wantName, np.name or np.dictated),
                        (ELI.wantShape, np.shape), (ELI.wantHeight, np.height), (ELI.wantWidth, np.width),
                        (ELI.wantMost, np.most), (ELI.wantClosest, np.closest), (ELI.wantRelation, np.relation),
                       (KNOW.wantOwner, np.owner), (TAUGHT.wantQuality, np.quality)):
        if value:
            triples.append((node, prop, Literal(value)))
    for prop, flag in ((ELI.wantPronoun, np.pronoun), (ELI.wantPointing, np.pointing),
                       (ELI.wantOther, np.other), (ELI.wantSuggestion, np.yes)):
        if flag:
            triples.append((node, prop, Literal(True)))
    for prop, landmark in zip((ELI.landmark, ELI.landmark2), np.landmarks):
        inner = BNode()
        triples.append((node, prop, inner))
        triples += pattern_triples(inner, landmark)
    return triples

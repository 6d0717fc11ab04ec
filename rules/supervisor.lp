% Supervisor decisions (paper Sec. 3.3, Fig. 19): accept, veto with a reason, or
% counter-propose an available item of the same therapeutic group.
%
% Facts the supervisor adds for each proposal (names are strings):
%   action(A).              the proposed action, e.g. "hand_give"
%   dispensing(A).          actions that put something into the patient's hands
%   medication.             the requested item is a drug in the taxonomy
%   item_class(C).          every class of the requested item, e.g. "NSAID"
%   group(G).               its therapeutic group, e.g. "Antacid"
%   has_model.  on_table.   the robot has a visual model of it / sees it on the table
%   known_patient.          the patient has a record on file
%   intolerant(C).          the patient cannot take drugs of class C
%   interval(C, S).         at least S seconds between two doses of class C
%   dose_age(C, A).         the patient's last dose of class C was A seconds before the
%                           proposal's time (shared clock)
%   candidate(X).           a medication on the table that the robot can see
%   candidate_class(X, C).  its classes
%   unidentified.           the item is named, but neither the taxonomy, the formulary nor
%                           the person has said what it is (never taken as safe)
%   unclassified.           the person said it is a medicine, of no class the taxonomy knows
%
% Output: exactly one verdict(Kind, Reason, Class), and alternative(X) when Kind is counter.

dispense :- action(A), dispensing(A), medication.
% An item nobody has identified is asked about before it is handed over.
ask_first :- action(A), dispensing(A), unidentified.

intolerant_class(C) :- dispense, item_class(C), intolerant(C).
too_soon_class(C) :- dispense, item_class(C), interval(C, I), dose_age(C, A), A < I.

first_intolerant(C) :- C = #min { D : intolerant_class(D) }, intolerant_class(C).
first_too_soon(C) :- C = #min { D : too_soon_class(D) }, too_soon_class(C).

blocked :- dispense, not known_patient.
blocked :- intolerant_class(_).
blocked :- too_soon_class(_).
blocked :- dispense, unclassified.

missing(unknown_item) :- dispense, not has_model.
missing(not_on_table) :- dispense, has_model, not on_table.

alt_bad(X) :- candidate_class(X, C), intolerant(C).
alt_bad(X) :- candidate_class(X, C), interval(C, I), dose_age(C, A), A < I.
alt_ok(X) :- candidate(X), group(G), candidate_class(X, G), not alt_bad(X).
alternative(X) :- missing(_), not blocked, X = #min { Y : alt_ok(Y) }, alt_ok(X).

verdict(veto, unknown_patient, G) :- dispense, not known_patient, group(G).
verdict(veto, intolerant, C) :- known_patient, first_intolerant(C).
verdict(veto, too_soon, C) :- known_patient, first_too_soon(C), not intolerant_class(_).
verdict(veto, no_known_dose, G) :- known_patient, dispense, unclassified, group(G),
                                   not intolerant_class(_), not too_soon_class(_).
verdict(veto, unidentified, none) :- ask_first.
verdict(counter, R, G) :- missing(R), not blocked, alternative(_), group(G).
verdict(veto, R, G) :- missing(R), not blocked, not alternative(_), group(G).

decided :- blocked.
decided :- missing(_).
verdict(accept, none, G) :- dispense, not decided, group(G).
verdict(accept, none, none) :- not dispense, not ask_first.

#show verdict/3.
#show alternative/1.

% How rules taught by talk apply to a decision (eli_kg/taught/compile.py writes the rules).
%
% Each taught rule R comes as
%   taught(R, What, A, Weight, Order).  What: forbid | permit (A: a command) | quality (A: a quality)
%   applies(R, O) :- object(O), has(O,F1,V1), ...   the objects its condition fits
%   denies(R).                          a general rule that denies its quality ("never fragile")
% and, per turn:
%   doing(A).            the command the request is about (its own, or the pending question's)
%   covers(A, B).        a rule about A is about B too ("touch" covers giving): data/taught_rules.toml
%   name_kind(N, K).     the learned name N is a kind of K (eli:itemKind, up rdfs:subClassOf)
%   kind_label(K, L).    the kind K is called L ("aspirin")
%   name_owner(N, P).    what is called N belongs to person P (eli:belongsTo)
%   overridden(R).       the person said yes to doing it this time despite R (a graded rule)
%   want(quality,Q).     the noun phrase names a quality: "grab the fragile thing" (quality_ok/1, read by reference.lp)
%   want(asked_quality,Q), about(O), needs(check).  "is the cup fragile?": quality_answer(R, yes|no|maybe)
% holds_from: the weight from which a general rule's quality holds (#const, eli_kg/taught/rule.py).

#defined taught/5. #defined applies/2. #defined denies/1. #defined doing/1. #defined covers/2.
#defined name_kind/2. #defined kind_label/2. #defined name_owner/2. #defined owner_iri/2. #defined shape/2.
#defined looks_like/2. #defined dominant/2. #defined image_x/2. #defined object/1.
#defined overridden/1. #defined want/2. #defined about/1. #defined candidate/1. #defined candidates/1. #defined needs/1. #defined too_big/1. #defined out_of_reach/1.
#const holds_from = 50.

% --- what an object is, as a rule's condition may ask
has(O,color,C) :- object(O), dominant(O,C).
has(O,name,N) :- object(O), looks_like(O,N).
has(O,name,L) :- object(O), looks_like(O,N), name_kind(N,K), kind_label(K,L).
has(O,kind,K) :- object(O), looks_like(O,N), name_kind(N,K).
has(O,owner,P) :- object(O), looks_like(O,N), name_owner(N,P).
has(O,owner,P) :- object(O), owner_iri(O,P).  % told of the object itself ("the blue cup is Anna's")
has(O,shape,S) :- object(O), shape(O,S).
% the part of the table: thirds of the span of what is on it
x_low(L) :- L = #min{ X : object(O), image_x(O,X) }, object(_).
x_high(H) :- H = #max{ X : object(O), image_x(O,X) }, object(_).
has(O,position,left) :- image_x(O,X), x_low(L), x_high(H), 3*X < 2*L + H.
has(O,position,right) :- image_x(O,X), x_low(L), x_high(H), 3*X > L + 2*H.
has(O,position,middle) :- image_x(O,X), x_low(L), x_high(H), 3*X >= 2*L + H, 3*X <= L + 2*H.

% --- general rules give qualities; where two disagree about an object, the later one wins
says(R,O,Q,yes) :- taught(R,quality,Q,W,_), applies(R,O), W >= holds_from, not denies(R).
says(R,O,Q,no) :- taught(R,quality,Q,W,_), applies(R,O), W >= holds_from, denies(R).
outvoted(R,O,Q) :- says(R,O,Q,P), taught(R,_,_,_,N), says(R2,O,Q,P2), P2 != P, taught(R2,_,_,_,N2), N2 > N.
has(O,quality,Q) :- says(R,O,Q,yes), not outvoted(R,O,Q).
quality_source(R,O,Q) :- says(R,O,Q,_), not outvoted(R,O,Q).

% --- a quality in a noun phrase: "grab the fragile thing", "which things are fragile?"
wants_quality :- want(quality,_).
quality_ok(O) :- object(O), not wants_quality.
quality_ok(O) :- object(O), want(quality,Q), has(O,quality,Q).

% --- "is the cup fragile?" (about(O), want(asked_quality,Q)): the general rule that gives or
% denies it (the latest, where several do), else the latest weak one ("sometimes fragile")
asked_quality(O,Q) :- needs(check), about(O), want(asked_quality,Q).
firm(R,yes) :- asked_quality(O,Q), quality_source(R,O,Q), says(R,O,Q,yes).
firm(R,no) :- asked_quality(O,Q), quality_source(R,O,Q), says(R,O,Q,no).
weak(R) :- asked_quality(O,Q), taught(R,quality,Q,W,_), applies(R,O), W < holds_from, not denies(R).
latest_firm(N) :- N = #max{ N2 : firm(R2,_), taught(R2,_,_,_,N2) }, firm(_,_).
latest_weak(N) :- N = #max{ N2 : weak(R2), taught(R2,_,_,_,N2) }, weak(_).
quality_answer(R,A) :- firm(R,A), taught(R,_,_,_,N), latest_firm(N).
quality_answer(R,maybe) :- weak(R), taught(R,_,_,_,N), latest_weak(N), not latest_firm(_).

% --- prohibitions and permissions of what is being done; the later rule wins
covers(A,A) :- taught(_,forbid,A,_,_).
covers(A,A) :- taught(_,permit,A,_,_).
about(R) :- taught(R,forbid,A,_,_), doing(D), covers(A,D).
about(R) :- taught(R,permit,A,_,_), doing(D), covers(A,D).
forbids(R,O) :- about(R), taught(R,forbid,_,_,_), applies(R,O).
permits(R,O) :- about(R), taught(R,permit,_,_,_), applies(R,O).
lifted(R,O) :- forbids(R,O), taught(R,_,_,_,N), permits(R2,O), taught(R2,_,_,_,N2), N2 > N.
holds_back(R,O) :- forbids(R,O), not lifted(R,O).
% "never" refuses; "usually don't" asks first, unless the person said yes to doing it this time
forbidden(O) :- holds_back(R,O), taught(R,_,_,W,_), W >= 100.
cautioned(O) :- holds_back(R,O), taught(R,_,_,W,_), W < 100, not overridden(R), not forbidden(O).
held_back(O) :- forbidden(O).
held_back(O) :- cautioned(O).
fired(R,O) :- holds_back(R,O).
% ... and the general rules that gave the object a quality the rule holding it back is about
fired(R,O) :- quality_source(R,O,_), holds_back(_,O).
fired(R2,O) :- lifted(R,O), permits(R2,O), taught(R,_,_,_,N), taught(R2,_,_,_,N2), N2 > N.

% A taught prohibition refuses the one object meant (the arm's own limits are said first).
decision(refuse,taught,O) :- needs(unique), candidates(1), candidate(O), forbidden(O),
    not too_big(O), not out_of_reach(O).
decision(caution,O) :- needs(unique), candidates(1), candidate(O), cautioned(O),
    not too_big(O), not out_of_reach(O).

#show fired/2.
#show forbidden/1.
#show cautioned/1.
#show quality_source/3.
#show quality_answer/2.

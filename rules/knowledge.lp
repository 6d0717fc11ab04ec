% Told facts in reference (issue 21): whose an object is, what kind its item is, and
% conditions told on a name. Facts handed in (eli_kg/reasoning/knowledge_facts.py):
%   owns(O,P).      O belongs to P (me: the patient; else the person's name)
%   is_a(O,N).      the item O looks like is of a kind called N ("pain reliever")
%   requires(N,C).  the name N is only for objects of dominant colour C
% What the utterance asks for: want(owner,P) ("my cup": P = me; "Anna's cup": P = anna).

#defined owns/2. #defined is_a/2. #defined requires/2. #defined want/2. #defined object/1.
#defined looks_like/2. #defined dominant/2.

% --- whose: "my cup", "Anna's cup"
wants_owner :- want(owner,_).
owner_ok(O) :- object(O), not wants_owner.
owner_ok(O) :- object(O), want(owner,P), owns(O,P).

% --- a kind said as a name: "give me a pain reliever" is any item of that kind
name_ok(O) :- object(O), want(name,N), is_a(O,N), not looks_like(O,N).

% --- "Tums has to be yellow": a look of another colour is not called Tums
name_unmet(O,N) :- looks_like(O,N), requires(N,C), not dominant(O,C).

% Questions about the scene (issue 20) over reference.lp's candidates: yes/no, lists, which.
%
% Facts handed in besides reference.lp's and decide.lp's:
%   needs(exist).   "is there a red thing?", "are there two white things?" (want(number,N))
%   needs(plural).  "what do you see?", "what color are the big ones?": every candidate
%   needs(which).   "which object is the biggest?": the candidates, pointed at and named
%   needs(check).   "is it big?", "is it red?" once "it" is resolved: about(O), want(check,P)
% clear_ratio: how much bigger, in percent, "clearly bigger" is.

#defined about/1. #defined needs/1. #defined want/2. #defined object/1. #defined pixels/2.
#defined dominant/2. #defined wants_size/0. #defined candidates/1. #defined position_ok/1.

#const clear_ratio = 150.

% --- plain size words, graded: "big" is clearly bigger than most of the other objects on the
% table, "small" clearly smaller. Counting, lists and yes/no questions are about every object
% that fits, so their size words are graded; a request about one object ranks (reference.lp:
% "the big white object" is the biggest white one, Fig. 5's comparative degree).
clearly_bigger(O,O2) :- pixels(O,N), pixels(O2,N2), O != O2, 100*N >= clear_ratio*N2.
n_objects(K) :- K = #count{ O : object(O) }.
smaller_ones(O,M) :- object(O), M = #count{ O2 : clearly_bigger(O,O2) }.
bigger_ones(O,M) :- object(O), M = #count{ O2 : clearly_bigger(O2,O) }.
size_grade(O,big) :- smaller_ones(O,M), n_objects(K), K > 1, 2*M > K - 1.
size_grade(O,small) :- bigger_ones(O,M), n_objects(K), K > 1, 2*M > K - 1.
size_grade(O,medium) :- object(O), not size_grade(O,big), not size_grade(O,small).

graded_size :- wants_size, needs(count).
graded_size :- wants_size, needs(exist).
graded_size :- wants_size, needs(plural).
size_ok(O) :- position_ok(O), graded_size, want(size,S), size_grade(O,S).

% --- "is there ...?": yes when something fits (as many as asked, if a number was said)
decision(yes) :- needs(exist), candidates(N), N > 0, not want(number,_).
decision(yes) :- needs(exist), want(number,N), candidates(N).
decision(no,N) :- needs(exist), candidates(N), not decision(yes).

% --- lists: every candidate, to be described ("I see ...", "They're white and green.")
decision(count,N) :- needs(plural), candidates(N).
decision(count,N) :- needs(which), candidates(N).

% --- "is it big?": the one object asked about has the property, or what it has instead
size_word(big). size_word(small).
holds :- needs(check), about(O), want(check,S), size_word(S), size_grade(O,S).
holds :- needs(check), about(O), want(check,C), not size_word(C), dominant(O,C).
decision(yes) :- needs(check), holds.
decision(no,G) :- needs(check), not holds, about(O), want(check,S), size_word(S), size_grade(O,G).
decision(no,color) :- needs(check), not holds, about(O), want(check,C), not size_word(C).

#show size_grade/2.

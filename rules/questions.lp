% Questions about the scene (issue 20) over reference.lp's candidates: yes/no, lists, which.
%
% Facts handed in besides reference.lp's and decide.lp's:
%   needs(exist).   "is there a red thing?", "are there two white things?" (want(number,N))
%   needs(plural).  "what do you see?", "what color are the big ones?": every candidate
%   needs(which).   "which object is the biggest?": the candidates, pointed at and named
%   needs(check).   "is it big?", "is it red?" once "it" is resolved: about(O), want(check,P)

#defined about/1. #defined needs/1. #defined want/2. #defined object/1. #defined grade/3.
#defined dominant/2. #defined candidates/1. #defined rank/2. #defined graded/1. #defined grading/0.

% --- plain size words, graded (rules/measures.lp's grade/3: "big" is clearly bigger than
% most others on the table). Counting, lists and yes/no questions are about every object that
% fits, so their size words are graded; a request about one object ranks (reference.lp: "the
% big white object" is the biggest white one, Fig. 5's comparative degree).
by_grade(M) :- rank(M,_), graded(M), needs(exist).
by_grade(M) :- rank(M,_), graded(M), needs(plural).
size_grade(O,big) :- grade(O,size,max).
size_grade(O,small) :- grade(O,size,min), not grade(O,size,max).
size_grade(O,medium) :- grading, object(O), not size_grade(O,big), not size_grade(O,small).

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
holds :- needs(check), about(O), want(check,C), not size_word(C), not shape_word(C), dominant(O,C).
decision(yes) :- needs(check), holds.
decision(no,G) :- needs(check), not holds, about(O), want(check,S), size_word(S), size_grade(O,G).
decision(no,color) :- needs(check), not holds, about(O), want(check,C), not size_word(C), not shape_word(C).
% "tell me if it is a box" (issue 22, grammar/procedures.grammar): a shape of rules/measures.lp
shape_word(box). shape_word(round). shape_word(ball).
holds :- needs(check), about(O), want(check,S), shape_word(S), shape(O,S).
% "No, it's a bottle.": the shape it has instead (box | round | ball), or none the depth image showed
has_shape :- about(O), shape(O,_).
decision(no,G) :- needs(check), not holds, about(O), want(check,S), shape_word(S), shape(O,G).
decision(no,shape) :- needs(check), not holds, about(O), want(check,S), shape_word(S), not has_shape.

#show size_grade/2.

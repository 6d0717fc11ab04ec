% Spatial relations in the person's frame (DESIGN.md: the person sits at the bottom of the
% image; table millimetres, x to the person's right, y away from them, toward the arm).
%
% Facts handed in besides measures.lp's:
%   ground(K,L).   L is one of the objects the K-th landmark may be ("next to the blue block":
%                  K = 1; "between the cup and the lettuce": K = 1 and 2), resolved first
%                  by the same rules (eli_kg/reasoning/decide.py)
%   want(relation,R).  the noun phrase is in relation R to its landmark(s)
% For yes/no questions and comparisons (eli_kg/dialog/handlers/verify.py, which.py):
%   subject(O).    the object asked about;  asked(R).  the relation asked about
%   asked_compare(W).  the comparative said (bigger, taller ...), compared as comparative/3 says
% Thresholds (#const, from data/spatial.toml): near_gap_mm, side_cone_pct, between_off_mm, same_pct.

#defined ground/2. #defined subject/1. #defined asked/1. #defined asked_compare/1. #defined at_mm/3.
#defined footprint_mm/3. #defined want/2. #defined object/1. #defined base/1.

% Relations between every two objects are worked out only when the request is about one
% (a noun phrase with a relation, or a yes/no question about one), not on every turn.
relations_needed :- want(relation,_).
relations_needed :- asked(_).

% --- directions: each object is left of, right of, in front of or behind another, by
% whether it lies more to the side than forward or back (side_cone_pct)
related(O,L,left_of) :- relations_needed, at_mm(O,XO,YO), at_mm(L,XL,YL), O != L, XL > XO, (XL-XO)*100 >= side_cone_pct*|YL-YO|.
related(O,L,right_of) :- relations_needed, at_mm(O,XO,YO), at_mm(L,XL,YL), O != L, XO > XL, (XO-XL)*100 >= side_cone_pct*|YL-YO|.
related(O,L,in_front_of) :- relations_needed, at_mm(O,XO,YO), at_mm(L,XL,YL), O != L, YL > YO, (YL-YO)*side_cone_pct > 100*|XL-XO|.
related(O,L,behind) :- relations_needed, at_mm(O,XO,YO), at_mm(L,XL,YL), O != L, YO > YL, (YO-YL)*side_cone_pct > 100*|XL-XO|.

% --- "the one on the far left / far right": the extreme one of those described, in the person's
% frame (table x), where the paper's left / middle / right (reference.lp) go by image column
leftmost_mm(X) :- want(position,far_left), X = #min{ X2 : base(O2), at_mm(O2,X2,_) }, base(O), at_mm(O,_,_).
rightmost_mm(X) :- want(position,far_right), X = #max{ X2 : base(O2), at_mm(O2,X2,_) }, base(O), at_mm(O,_,_).
position(O,far_left) :- base(O), at_mm(O,X,_), leftmost_mm(X).
position(O,far_right) :- base(O), at_mm(O,X,_), rightmost_mm(X).

% --- next to: the footprints at most near_gap_mm apart (centre distance less both radii)
radius(O,R) :- relations_needed, footprint_mm(O,L,_), R = L/2.
radius(O,0) :- relations_needed, at_mm(O,_,_), not footprint_mm(O,_,_).
related(O,L,next_to) :- relations_needed, at_mm(O,XO,YO), at_mm(L,XL,YL), O != L, radius(O,RO), radius(L,RL),
                        (XO-XL)*(XO-XL) + (YO-YL)*(YO-YL) <= (near_gap_mm+RO+RL)*(near_gap_mm+RO+RL).

% --- between A and B: past A and short of B along the line from A to B, and at most
% between_off_mm off it (centimetres here, so the squares stay small)
between(O,A,B) :- ground(_,A), ground(_,B), A != B, at_mm(O,X0,Y0), O != A, O != B,
                  at_mm(A,XA0,YA0), at_mm(B,XB0,YB0),
                  X = X0/10, Y = Y0/10, XA = XA0/10, YA = YA0/10, XB = XB0/10, YB = YB0/10,
                  T = (X-XA)*(XB-XA) + (Y-YA)*(YB-YA), L2 = (XB-XA)*(XB-XA) + (YB-YA)*(YB-YA),
                  T > 0, T < L2, C = (X-XA)*(YB-YA) - (Y-YA)*(XB-XA),
                  C*C*100 <= between_off_mm*between_off_mm*L2.

% --- a noun phrase with a relation: related to what its landmark may be (to one of each of two)
two_grounds :- ground(2,_).
wants_relation :- want(relation,_).
relation_ok(O) :- object(O), not wants_relation.
relation_ok(O) :- want(relation,R), R != between, related(O,L,R), ground(1,L), not two_grounds.
relation_ok(O) :- want(relation,R), R != between, related(O,L,R), ground(1,L), related(O,L2,R), ground(2,L2).
relation_ok(O) :- want(relation,between), between(O,A,B), ground(1,A), ground(2,B).
relation_ok(O) :- want(relation,between), between(O,A,B), ground(1,A), ground(1,B), not two_grounds.

% --- "is A next to B?": yes, or no with where A is instead
verdict(yes) :- asked(R), R != between, subject(O), ground(1,L), related(O,L,R).
verdict(yes) :- asked(between), subject(O), ground(1,A), ground(2,B), between(O,A,B).
verdict(yes) :- asked(between), subject(O), ground(1,A), ground(1,B), between(O,A,B), not two_grounds.
verdict(no,D) :- asked(R), not verdict(yes), subject(O), ground(1,L), related(O,L,D), D != next_to, D != R.
verdict(no,between) :- asked(between), not verdict(yes).

% --- "is it taller than the green thing?" and "which is bigger, the red one or the blue one?";
% within same_pct percent of each other they are about the same
comparative(bigger,size,max). comparative(smaller,size,min).
comparative(taller,height,max). comparative(shorter,height,min).
comparative(wider,width,max). comparative(narrower,width,min).
compare(M,D) :- asked_compare(W), comparative(W,M,D).
compared(M) :- compare(M,_).
beats(O,L) :- compare(M,max), measure(O,M,V), measure(L,M,W), O != L, V*100 > same_pct*W.
beats(O,L) :- compare(M,min), measure(O,M,V), measure(L,M,W), O != L, V*same_pct < W*100.
verdict(yes) :- compare(_,_), subject(O), ground(1,L), beats(O,L).
verdict(no,same) :- compare(_,_), subject(O), ground(1,L), not beats(O,L), not beats(L,O), O != L.
verdict(no,opposite) :- compare(_,_), subject(O), ground(1,L), beats(L,O).
which_one(A) :- compare(_,_), ground(1,A), ground(2,B), beats(A,B).
which_one(B) :- compare(_,_), ground(1,A), ground(2,B), beats(B,A).
which_same :- compare(_,_), ground(1,A), ground(2,B), A != B, not beats(A,B), not beats(B,A).

#show verdict/1.
#show verdict/2.
#show which_one/1.
#show which_same/0.
#show compared/1.

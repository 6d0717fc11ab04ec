% Decisions: act, ask, suggest, refuse, count — read back by eli_kg/reasoning/decide.py.
%
% Facts handed in besides reference.lp's:
%   needs(grasp).  needs(reach).  the command's physical demands (from data/commands.toml)
%   needs(unique). the request is about one object (commands, what-colour, what-is, where)
%   needs(count).  the request counts ("how many ... do you see?")
%   width_mm(O,W). distance_mm(O,D).   estimated from the camera
%   limit(grip_mm,W). limit(reach_mm,R).  the arm's limits (actuation/constants.py)

%   unsure_name(O). it looks like another robot's view of a name this robot knows by its own
#defined needs/1. #defined width_mm/2. #defined distance_mm/2. #defined limit/2. #defined unsure_name/1.
#defined held_back/1.

too_big(O) :- candidate(O), needs(grasp), width_mm(O,W), limit(grip_mm,G), W > G.
out_of_reach(O) :- candidate(O), needs(reach), distance_mm(O,D), limit(reach_mm,R), D > R.

% Found by a name whose views disagree between robots: point and ask first ("Is this the Tums?").
unsure(O) :- candidate(O), want(name,_), unsure_name(O).

% One referent: act on it, unless the arm's limits forbid it.
% ... and unless a taught prohibition forbids it (rules/taught.lp).
decision(act,O) :- needs(unique), candidates(1), candidate(O), not too_big(O), not out_of_reach(O), not unsure(O), not held_back(O).
decision(confirm_name,O) :- needs(unique), candidates(1), candidate(O), unsure(O), not too_big(O), not out_of_reach(O), not held_back(O).
decision(refuse,too_big,O) :- needs(unique), candidates(1), too_big(O).
decision(refuse,out_of_reach,O) :- needs(unique), candidates(1), out_of_reach(O), not too_big(O).

% Two: suggest one by pointing (the most recently mentioned, else the leftmost).
pick_recent(R) :- R = #max{ R2 : candidate(O2), focus(O2,R2) }, candidate(O3), focus(O3,_).
suggest(O) :- candidate(O), focus(O,R), pick_recent(R).
suggest(O) :- candidate(O), image_x(O,X), X = #min{ X2 : candidate(O2), image_x(O2,X2) }, not pick_recent(_).
decision(suggest,O) :- needs(unique), candidates(2), suggest(O), not want(other).
% After "the other one" two may still remain: ask rather than guess again.
decision(confused,2) :- needs(unique), candidates(2), want(other).

% Three or more: ask which.
decision(confused,N) :- needs(unique), candidates(N), N > 2.

% None: say what was not seen.
decision(none) :- needs(unique), candidates(0).

decision(count,N) :- needs(count), candidates(N).

#show decision/1.
#show decision/2.
#show decision/3.
#show candidate/1.

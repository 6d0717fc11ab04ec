% Placing (issue 20): where on the table to set an object down, for "put it down",
% "put the red block next to the blue one", "move the cup to the left", "put it back".
% Every place offered is free (clear of every other perceived object), reachable (within
% the arm's reach, on the table, outside the transfer zone) and in the relation asked for.
% The planner then rehearses the whole motion to it before the arm moves (safe).
%
% Frame: the person's. Table millimetres from the table centre, x to the person's right,
% y away from the person (towards the robot); so "left" is smaller x, "closer to me"
% smaller y, "in front of X" between X and the person (DESIGN.md).
%
% Facts, from perception (eli_kg/dialog/placing.py):
%   spot(S, X, Y).          a candidate spot S on a grid over the table
%   moved(R).               the footprint radius of the object to set down
%   from(X, Y).             where that object stands now (or stood before it was taken)
%   other(O, X, Y, R).      every other perceived object: centre and footprint radius
%   landmark(O).            the object a relation is about ("next to the blue one")
%   back_to(X, Y).          "put it back": where the object stood before the last move
%   base(X, Y).             the arm's base
%   zone(X, Y, R).          the transfer zone (where the person takes things)
%   want(Relation).         down | back | left | right | nearer | further
%                           | next_to | left_of | right_of | in_front_of | behind
% #const values (data/placing.toml; the arm's reach from actuation/constants.py):
%   room_mm, back_room_mm, table_mm, near_gap_mm, align_mm, shift_mm, shift_min_mm, back_mm,
%   reach_min_mm, reach_max_mm.
% Output: place(X, Y, Cost) for every acceptable spot, the lower the cost the better,
% and best(X, Y) for the one the robot tries first.

#defined landmark/1. #defined back_to/2. #defined other/4.

% --- free and reachable ------------------------------------------------------------------
% putting back, the object stood there before: what is near it now only has to leave it room
room(room_mm) :- not want(back).
room(back_room_mm) :- want(back).
taken(S) :- spot(S, X, Y), moved(R), room(M), other(O, OX, OY, RO), (X-OX)**2 + (Y-OY)**2 < (R+RO+M)**2.
% the transfer zone is kept clear for the person's hand, unless the object stood there before
in_zone(S) :- spot(S, X, Y), moved(R), zone(ZX, ZY, ZR), (X-ZX)**2 + (Y-ZY)**2 < (ZR+R)**2, not want(back).
on_table(S) :- spot(S, X, Y), X*X + Y*Y <= table_mm**2.
on_table(S) :- spot(S, _, _), want(back).  % within the arm's reach, it may go back where it stood
reachable(S) :- spot(S, X, Y), base(BX, BY), on_table(S),
                (X-BX)**2 + (Y-BY)**2 >= reach_min_mm**2, (X-BX)**2 + (Y-BY)**2 <= reach_max_mm**2.
open(S) :- spot(S, _, _), reachable(S), not taken(S), not in_zone(S).

% --- relations to another object, in the person's frame ----------------------------------
% next to: beside it, footprints at most near_gap_mm apart; level with it (left or right)
% is preferred over in front or behind.
fits(S, C) :- want(next_to), open(S), spot(S, X, Y), moved(R), landmark(L), other(L, LX, LY, RL),
              (X-LX)**2 + (Y-LY)**2 <= (R+RL+near_gap_mm)**2, C = |X-LX| + 2*|Y-LY|.
% left of / right of: wholly to that side, within align_mm of its line, and more to the side
% than forward or back (as rules/relations.lp says "left of"); the nearest first.
fits(S, C) :- want(left_of), open(S), spot(S, X, Y), moved(R), landmark(L), other(L, LX, LY, RL),
              X <= LX - RL - R, |Y-LY| <= align_mm, LX-X >= |Y-LY|, C = (LX-X) + 2*|Y-LY|.
fits(S, C) :- want(right_of), open(S), spot(S, X, Y), moved(R), landmark(L), other(L, LX, LY, RL),
              X >= LX + RL + R, |Y-LY| <= align_mm, X-LX >= |Y-LY|, C = (X-LX) + 2*|Y-LY|.
% in front of: between it and the person; behind: on its far side (more that way than sideways).
fits(S, C) :- want(in_front_of), open(S), spot(S, X, Y), moved(R), landmark(L), other(L, LX, LY, RL),
              Y <= LY - RL - R, |X-LX| <= align_mm, LY-Y > |X-LX|, C = (LY-Y) + 2*|X-LX|.
fits(S, C) :- want(behind), open(S), spot(S, X, Y), moved(R), landmark(L), other(L, LX, LY, RL),
              Y >= LY + RL + R, |X-LX| <= align_mm, Y-LY > |X-LX|, C = (Y-LY) + 2*|X-LX|.

% --- moves of the object itself ----------------------------------------------------------
% to the left / right / closer / further: at least shift_min_mm that way, about shift_mm,
% staying within align_mm of its line.
fits(S, C) :- want(left), open(S), spot(S, X, Y), from(FX, FY),
              X <= FX - shift_min_mm, |Y-FY| <= align_mm, C = |FX-X-shift_mm| + 2*|Y-FY|.
fits(S, C) :- want(right), open(S), spot(S, X, Y), from(FX, FY),
              X >= FX + shift_min_mm, |Y-FY| <= align_mm, C = |X-FX-shift_mm| + 2*|Y-FY|.
fits(S, C) :- want(nearer), open(S), spot(S, X, Y), from(FX, FY),
              Y <= FY - shift_min_mm, |X-FX| <= align_mm, C = |FY-Y-shift_mm| + 2*|X-FX|.
fits(S, C) :- want(further), open(S), spot(S, X, Y), from(FX, FY),
              Y >= FY + shift_min_mm, |X-FX| <= align_mm, C = |Y-FY-shift_mm| + 2*|X-FX|.
% put it back: within back_mm of where it stood before the last move.
fits(S, C) :- want(back), open(S), spot(S, X, Y), back_to(BX, BY),
              |X-BX| + |Y-BY| <= back_mm, C = |X-BX| + |Y-BY|.
% put it down: the free spot nearest to where it was taken from.
fits(S, C) :- want(down), open(S), spot(S, X, Y), from(FX, FY), C = |X-FX| + |Y-FY|.

place(X, Y, C) :- fits(S, C), spot(S, X, Y).
least(M) :- M = #min{ C, S : fits(S, C) }, fits(_, _).
best(X, Y) :- least(M), S = #min{ S2 : fits(S2, M) }, fits(S, M), spot(S, X, Y).

#show place/3.
#show best/2.

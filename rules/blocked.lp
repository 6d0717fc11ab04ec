% When no safe motion reaches the object the person meant (issue 19, "safe hands in clutter"):
% refuse, naming what is in the way, or offer to move it out of the way first when the
% robot can carry it off safely itself. Facts, from the planner's refusal and perception:
%   blocked_by(O).        the perceived object O stands in the way of every safe plan
%   blocked_by(table).    no plan clears the table itself
%   width_mm(O, W).       O's perceived width across the gripper, millimetres
%   height_mm(O, H).      O's perceived height
%   reach_mm(O, D).       O's distance from the arm's base
%   task_grasps.          the refused routine takes hold of the object (grab, give): only
%                         then is moving the obstacle first worth offering (a pointing
%                         gesture that cannot be made safely is just refused)
% #const grip_mm, lift_mm, reach_mm: what the arm can grasp, lift and reach.
% Output: exactly one decision(Kind, O): offer_move or refuse_blocked.

movable(O) :- blocked_by(O), O != table, width_mm(O, W), W <= grip_mm,
              height_mm(O, H), H <= lift_mm, reach_mm(O, D), D <= reach_mm.

offer(O) :- movable(O), task_grasps.
decision(offer_move, O) :- offer(O).
decision(refuse_blocked, O) :- blocked_by(O), not offer(O).

#show decision/2.

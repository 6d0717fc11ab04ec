% A fixed test scene, as the facts FactBuilder makes for it: the rules in rules/ are
% ground and solved on it whenever they are loaded, so a rule that cannot be ground
% (an unsafe variable) or a decide.lp that decides nothing is refused at once, with
% its file and line, instead of failing at every later turn. Not a rules file itself.
%
% The table: a blue block on the left, a white box on the right; the user asks
% "Eli, what color is the object on the left?" (needs(unique), want(position,left)).
limit(grip_mm,68).
limit(reach_mm,800).
needs(unique).
object(o1).
pixels(o1,900).
image_x(o1,100).
dominant(o1,blue).
width_mm(o1,50).
distance_mm(o1,608).
object(o2).
pixels(o2,901).
image_x(o2,300).
dominant(o2,white).
width_mm(o2,50).
distance_mm(o2,608).
share(o1,blue,100).
share(o2,white,100).
want(position,left).

% Shapes, sizes and grades from what the depth image showed (rules/reference.lp uses them).
%
% Facts handed in by the reasoner (eli_kg/reasoning/facts.py), from the scene graph:
%   solid(O,S).            its perceived footprint is a box or a cylinder
%   footprint_mm(O,L,W).   the footprint's sides, long then short (a cylinder: its diameter twice)
%   height_mm(O,H).        its top above the table
%   at_mm(O,X,Y).          its footprint's centre on the table (x to the person's right, y away)
%   robot_at(X,Y).         the arm's base on the table
% What the noun phrase asks for: want(shape,S) (box | round | ball), want(height,tall|short),
% want(width,wide|narrow), want(most,C) (a colour), want(closest,me|you), and want(size,big|small).
% Thresholds (#const, from data/spatial.toml): round_tall_pct, ball_low_pct, clearly_pct.

#defined solid/2. #defined footprint_mm/3. #defined height_mm/2. #defined at_mm/3. #defined robot_at/2.
#defined want/2. #defined needs/1. #defined pixels/2. #defined share/3. #defined width_mm/2. #defined object/1.

% --- shape nouns: box/block = a rectangular footprint; bottle/can/cup = round and taller
% than wide; ball = round and about as tall as wide. "thing" and "object" ask nothing.
shape(O,box) :- solid(O,box).
shape(O,round) :- solid(O,cylinder), height_mm(O,H), footprint_mm(O,L,_), H*100 >= round_tall_pct*L.
shape(O,ball) :- solid(O,cylinder), height_mm(O,H), footprint_mm(O,L,_), H*100 < round_tall_pct*L,
                 H*100 >= ball_low_pct*L.
wants_shape :- want(shape,_).
shape_ok(O) :- object(O), not wants_shape.
shape_ok(O) :- object(O), want(shape,S), shape(O,S).

% --- what can be compared: size (footprint and height, cm3; the blob's pixels when some
% object has no depth), height, width (the footprint's long side), a colour's share,
% nearness to the person (y) and to the arm (squared distance).
volume(O,V) :- solid(O,box), footprint_mm(O,L,W), height_mm(O,H), V = (L*W/100)*H/10.
volume(O,V) :- solid(O,cylinder), not shape(O,ball), footprint_mm(O,L,W), height_mm(O,H),
               V = (L*W/100)*H/10*785/1000.
% a ball fills about half its bounding box (pi/6), not a cylinder's pi/4
volume(O,V) :- shape(O,ball), footprint_mm(O,L,W), height_mm(O,H), V = (L*W/100)*H/10*524/1000.
unsized :- object(O), not volume(O,_).
measure(O,size,V) :- volume(O,V), not unsized.
measure(O,size,N) :- pixels(O,N), unsized.
measure(O,height,H) :- height_mm(O,H).
measure(O,width,L) :- footprint_mm(O,L,_).
measure(O,width,W) :- width_mm(O,W), not footprint_mm(O,_,_).
measure(O,share(C),P) :- want(most,C), share(O,C,P).
measure(O,share(C),0) :- want(most,C), object(O), not share(O,C,_).
measure(O,from_me,Y) :- at_mm(O,_,Y).
measure(O,from_you,D) :- at_mm(O,X,Y), robot_at(RX,RY), D = (X-RX)*(X-RX) + (Y-RY)*(Y-RY).

% --- what the words rank by: the most or the least of a measure
rank(size,max) :- want(size,big).
rank(size,min) :- want(size,small).
rank(height,max) :- want(height,tall).
rank(height,min) :- want(height,short).
rank(width,max) :- want(width,wide).
rank(width,min) :- want(width,narrow).
rank(share(C),max) :- want(most,C).
rank(from_me,min) :- want(closest,me).
rank(from_you,min) :- want(closest,you).

% --- graded words: "big" = clearly bigger than most others on the table (more than half
% of them), so "how many big things do you see?" counts every big one.
% Grades are worked out only for the requests that use them (counts, yes/no, lists, "which"):
% every pair of objects is compared, which a turn about one object need not pay for.
graded(size). graded(height). graded(width).
grading_need(count). grading_need(exist). grading_need(plural). grading_need(which). grading_need(check).
grading :- needs(G), grading_need(G).
on_table(N) :- grading, N = #count{ O : object(O) }.
clearly_more(O,Q,M) :- grading, graded(M), measure(O,M,V), measure(Q,M,W), O != Q, V*100 >= clearly_pct*W.
clearly_less(O,Q,M) :- grading, graded(M), measure(O,M,V), measure(Q,M,W), O != Q, V*clearly_pct <= W*100.
grade(O,M,max) :- grading, graded(M), measure(O,M,_), on_table(N), K = #count{ Q : clearly_more(O,Q,M) }, 2*K >= N.
grade(O,M,min) :- grading, graded(M), measure(O,M,_), on_table(N), K = #count{ Q : clearly_less(O,Q,M) }, 2*K >= N.

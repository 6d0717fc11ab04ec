% Reference resolution: which scene objects a noun phrase can mean.
%
% Facts handed in by the reasoner (eli_kg/reasoning/facts.py), all drawn from memory:
%   object(O).              an object the camera sees now
%   pixels(O,N).            its blob size in pixels (size is a ranking, not a threshold)
%   image_x(O,X).           image column of its base point (left = small X)
%   share(O,C,P).           P percent of its pixels are of colour class C
%   dominant(O,C).          its dominant colour
%   looks_like(O,Name).     its nearest visual model (within the maximum difference) names it
%   pointed(O).             the user's hand pointed at it for this utterance
%   focus(O,R).             it was talked about; larger R = more recent
%   suggested(O).           the robot last suggested it ("Do you mean this one?")
%   asked_about(O).         it was one of the candidates of the pending question
% What the utterance asks for (from its query pattern in the dialog graph):
%   want(color,C). want(position,P). want(size,S). want(name,N).
%   want(pronoun). want(pointing). want(other). want(yes). want(within_question).

#defined object/1. #defined pixels/2. #defined image_x/2. #defined share/3.
#defined dominant/2. #defined looks_like/2. #defined pointed/1. #defined focus/2.
#defined suggested/1. #defined asked_about/1. #defined want/1. #defined want/2. #defined needs/1.
#defined shape_ok/1. #defined relation_ok/1. #defined owner_ok/1. #defined quality_ok/1. #defined name_unmet/2. #defined rank/2. #defined measure/3. #defined graded/1. #defined grade/3.

% minor_share: percent of pixels that lets a minor colour select ("the red one"); a #const
% given by eli_kg/reasoning/facts.py (rule_constants) from perception/config.py MINOR_COLOR_SHARE.

% --- colour: dominant colour first; a minor colour only when nothing is dominant in it
wants_color :- want(color,_).
dominant_match(O) :- object(O), want(color,C), dominant(O,C).
any_dominant_match :- dominant_match(_).
color_ok(O) :- object(O), not wants_color.
color_ok(O) :- dominant_match(O).
color_ok(O) :- object(O), want(color,C), share(O,C,P), P >= minor_share, not any_dominant_match.

% --- names: the object's visual model says so
wants_name :- want(name,_).
name_ok(O) :- object(O), not wants_name.
% ... unless a condition told on the name fails (rules/knowledge.lp: name_unmet)
name_ok(O) :- object(O), want(name,N), looks_like(O,N), not name_unmet(O,N).

% --- deixis and anaphora narrow the field before position and size are ranked
has_focus :- focus(O,_), object(O).
latest_focus(R) :- R = #max{ R2 : focus(O2,R2), object(O2) }, has_focus.
it(O) :- focus(O,R), latest_focus(R), object(O).
% Nothing talked about yet: every object stays possible, so "it" is clear only
% when one object is on the table (and the robot asks which otherwise).
it(O) :- object(O), not has_focus.

someone_pointed :- pointed(_).
% "this"/"that": the pointed object; without a gesture, the one in focus.
deixis_ok(O) :- pointed(O).
deixis_ok(O) :- it(O), not someone_pointed.

% An answer to "Which of the N things do you mean?" picks among the ones asked about.
in_question(O) :- object(O), not want(within_question).
in_question(O) :- want(within_question), asked_about(O).
% shape nouns (rules/measures.lp), relations to landmarks (rules/relations.lp) and whose it is
% (rules/knowledge.lp) and the qualities taught rules give (rules/taught.lp) as well
described(O) :- in_question(O), color_ok(O), name_ok(O), shape_ok(O), relation_ok(O), owner_ok(O), quality_ok(O).

base(O) :- described(O), not want(pronoun), not want(pointing), not want(other), not want(yes).
base(O) :- described(O), want(pronoun), it(O).
base(O) :- described(O), want(pointing), deixis_ok(O).
% "No, the other one": the pending question's candidates other than the suggestion.
base(O) :- want(other), asked_about(O), not suggested(O), object(O).
base(O) :- want(other), object(O), not suggested(O), not any_asked.
any_asked :- asked_about(_).
% "Yes" / "this one": the suggestion.
base(O) :- want(yes), suggested(O), object(O).

% --- position (section 2.2): leftmost, rightmost, and middle = closest to their average
wants_position :- want(position,_).
leftmost_x(X) :- X = #min{ X2 : base(O2), image_x(O2,X2) }, base(_).
rightmost_x(X) :- X = #max{ X2 : base(O2), image_x(O2,X2) }, base(_).
position(O,left) :- base(O), image_x(O,X), leftmost_x(X).
position(O,right) :- base(O), image_x(O,X), rightmost_x(X).
middle_gap(O,G) :- base(O), image_x(O,X), leftmost_x(L), rightmost_x(R), G = |2*X - L - R|.
position(O,middle) :- middle_gap(O,G), G = #min{ G2 : middle_gap(_,G2) }.
position_ok(O) :- base(O), not wants_position.
position_ok(O) :- base(O), want(position,P), position(O,P).

% --- size as a ranking: "the big white object" is the biggest white one; so are height,
% width, a colour's share and nearness (rank/2, measure/3 in rules/measures.lp). When
% counting, the graded words (big, tall, wide) mean clearly more than most on the table.
by_grade(M) :- rank(M,_), graded(M), needs(count).
top(M,V) :- rank(M,max), not by_grade(M), V = #max{ V2 : position_ok(O2), measure(O2,M,V2) }, position_ok(_).
top(M,V) :- rank(M,min), not by_grade(M), V = #min{ V2 : position_ok(O2), measure(O2,M,V2) }, position_ok(_).
at_top(O,M) :- position_ok(O), measure(O,M,V), top(M,V).
off_rank(O) :- position_ok(O), rank(M,_), not by_grade(M), not at_top(O,M).
off_rank(O) :- position_ok(O), rank(M,D), by_grade(M), not grade(O,M,D).
size_ok(O) :- position_ok(O), not off_rank(O).

candidate(O) :- size_ok(O).
candidates(N) :- N = #count{ O : candidate(O) }.

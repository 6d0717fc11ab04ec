% Standing orders (issue 22 item 3): which active orders are carried out now.
% Facts (eli_kg/orders/source.py, from memory):
%   sees_order(O).            O waits to see an object
%   want(O,A,V).              ... whose attribute A (name | color | shape) is V
%   clock_order(O,D).         O waits for the clock: due at minute D (minutes since the epoch)
%   now(N).                   the clock, in the same minutes
%   object(X). has(X,A,V).    what is on the table now, and each object's attributes
%   point_order(O).           O waits for the person to point at an object (want/3: one that fits)
%   pointed(X).               at a pointing gesture only: the object pointed at
#defined sees_order/1. #defined want/3. #defined clock_order/2. #defined object/1. #defined has/3.
#defined point_order/1. #defined pointed/1.

% An object fits a "sees" order when it has every attribute the order asks for.
miss(O,X) :- sees_order(O), object(X), want(O,A,V), not has(X,A,V).
fits(O,X) :- sees_order(O), object(X), not miss(O,X).
due(O) :- fits(O,_).

% A reminder is due once the clock has reached its time (a clock step may jump past it).
due(O) :- clock_order(O,D), now(N), N >= D.

% A pointing order is due at a gesture that picked out an object (never at a clock step) that
% has every attribute the order asks for ("whenever I point at a bottle"); an order about any
% object asks for none.
point_miss(O,X) :- point_order(O), pointed(X), want(O,A,V), not has(X,A,V).
due(O) :- point_order(O), pointed(X), not point_miss(O,X).

#show due/1.

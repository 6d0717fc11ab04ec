% Motivation: the paper's four rules over <S, E, A> triples (section 4, Fig. 22; issue 17).
% Run at every perception cycle and clock tick by eli_kg/motivation/rules.py.
%
% Facts (drawn from the motivation graph and the moment):
%   triple(T).          an <S, E, A> triple
%   band(T, M).         S: its usual minute of the day (absent: any time); the clock is a
%                       circle, so a band at 23:50 holds at 00:15
%   weekday_seen(T, K). S: it was seen on K days of today's weekday (absent: none)
%   weekday_passed(T, K). S: today's weekday came round K times between its first and last
%                       day without it (absent: none)
%   needs(T, O).        S: learned object O was on the table each time
%   event(T, K, X).     E: event kind K about object X
%   act(T, R, X).       A: routine R on object X
%   interest(T, I).     I(E), decayed, in thousandths
%   days(T, N).         on how many days it was seen
%   wanted(T).          its event is one the person wants (a request)
%   not_again(T).       the person said "don't offer that again"
%   seen_today(T).      it already happened today (the person asked already)
%   latched(T).         a desire for it was latched today (a persistent directive)
%   offered(T).         the robot already offered it today
%   attended(T).        the robot already said it is looking for what S needs
%   ("today" of a triple: the day of its band's occurrence nearest to now)
%   now(M).             the minute of the day
%   on_table(O).        a learned object seen on the table now
%   pending.            the robot's question is waiting for an answer
%   happening(K, X).    an event noticed this moment (rule 1)
%   base_interest(K, I). I(E) of an event kind, in thousandths
% Constants (data/motivation.toml [habit]): similar, lead, attend, desire_at, record_at, min_days.

#const similar = 45.
#const lead = 10.
#const attend = 20.
#const desire_at = 400.
#const record_at = 200.
#const min_days = 3.

% --- rule 1: S & E & A & I(E) -> <S, E, A>: record only what is interesting
record(K, X) :- happening(K, X), base_interest(K, I), I >= record_at.

% how far now is after the usual minute, the short way round the clock (-720 .. 719)
after(T, D) :- band(T, B), now(N), D = (N - B + 2160) \ 1440 - 720.

% the time part of S holds: near the usual minute (or S has no time)
time_near(T) :- after(T, D), D >= -similar, D <= similar.
time_near(T) :- triple(T), not band(T, _).
% the day part of S: a habit never seen on this weekday, though the weekday came round twice
% in its span, is a habit of other days (only on Sundays: it predicts Sundays)
other_weekday(T) :- weekday_passed(T, K), K >= 2, not weekday_seen(T, _).
missing(T, O) :- needs(T, O), not on_table(O).
situation(T) :- time_near(T), not missing(T, _).

% --- rule 2: <S, E, A> & S & I(E) -> D(E): an affordance latches a desire, if still interesting
habitual(T) :- days(T, N), N >= min_days.
habitual(T) :- triple(T), not days(T, _).
desire(T) :- wanted(T), time_near(T), habitual(T), interest(T, I), I >= desire_at,
             not not_again(T), not seen_today(T), not other_weekday(T).
desire(T) :- latched(T), time_near(T), not not_again(T), not seen_today(T).   % persistent
latch(T) :- desire(T), not latched(T).
desired(K, X) :- desire(T), event(T, K, X).

% --- rule 3: D(E) & <S, E, A> & S -> A: a policy proposes the action (as an offer)
due(T) :- after(T, D), D >= -lead, D <= similar.
due(T) :- triple(T), not band(T, _).
propose(T, R, X) :- desired(K, Y), event(T, K, Y), act(T, R, X), situation(T), due(T),
                    not not_again(T), not offered(T), not pending.

% --- rule 4: D(E) & <S, E, A> -> I(S): interest in a situation that would bring the event about
interested(T, O) :- desired(K, Y), event(T, K, Y), missing(T, O).
soon(T) :- after(T, D), D >= -lead - attend, D <= similar.
soon(T) :- triple(T), not band(T, _).
attend(T, O) :- interested(T, O), soon(T), desire(T), not attended(T), not offered(T), not pending.

#show record/2.
#show latch/1.
#show propose/3.
#show interested/2.
#show attend/2.

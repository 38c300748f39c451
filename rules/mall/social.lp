% ---------------------------------------------------------------------------------------------
% Social rules for the mall robot, as constraints on plans. They are kept apart from the
% action domain (domain.lp) so they can be read and changed on their own.
% Hall's zones come from perception as zone(P,Z): intimate < 0.45 m, personal < 1.2 m,
% social < 3.6 m, public beyond. Thresholds come from data/mall.yaml as threshold(K,N).
% ---------------------------------------------------------------------------------------------

#program base.

% More people near the robot than the thresholds allow.
busy    :- detectedPeople(r,N), threshold(busy,M), N > M.
crowded :- detectedPeople(r,N), threshold(crowded,M), N > M.

% Slower in a crowd: the executive drives every motion of this plan at this speed.
speed(crowd)  :- busy.
speed(normal) :- not busy.

#program step(t).

% When it is crowded the robot must not move its base at all.
:- occurs(A,t), motion(A), crowded.

% Speak only to someone in social range who faces the robot, and face them first.
:- occurs(say(P,_),t), not holds(near(P),t-1).
:- occurs(say(P,_),t), not holds(attending(P),t-1).
:- occurs(say(P,_),t), not holds(faced(P),t-1).

% Never plan into a person's personal or intimate zone. approach(P) ends in P's social zone,
% so approaching someone already closer than that would mean moving into their space.
:- occurs(approach(P),t), holds(close(P),t-1).
% Nor drive off (goto/guide) past someone standing inside the robot's personal zone: it must
% wait for them to step back. Facing and talking to them is fine.
:- occurs(A,t), motion(A), holds(close(_),t-1).

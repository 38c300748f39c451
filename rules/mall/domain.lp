% ---------------------------------------------------------------------------------------------
% The mall robot's action domain: actions, preconditions, effects and inertia.
%
% Read together with map.lp (derived map knowledge) and social.lp (the social rules).
% The instance comes from Python as facts, made fresh for each planning call:
%   map:        location(L), conn(A,B), dist(A,B,D) (decimetres), shop(S), sells(S,I), exit(L),
%               threshold(busy,N), threshold(crowded,N)
%   sensors:    at(r,L), personAt(P,L), inSocialRange(r,P), zone(P,Z), robotFacing(r,P),
%               humanFacingRobot(r,P), going(P,exit), going(P,r), standing(P),
%               detectedPeople(r,N)
%   monitoring: blocked(A,B)  -- a connection found blocked while executing an earlier plan
%               said(P,M)     -- a message of this task already delivered before a replan
%   goals:      goal(deliver(P,M)), goal(tell_where(P,S)), goal(guide(P,L))
% Person names are strings ("Tina"); messages M are terms chosen by Python (m(1)); the words of
% a message never enter ASP.
%
% Multi-shot layout (as in clingo's incmode and Towers of Hanoi examples): base is grounded
% once, step(t) adds the action at time t (state t-1 -> t), check(t) states the goal under the
% external query(t), which Python sets true only for the current horizon.
% ---------------------------------------------------------------------------------------------

#program base.

% Instance predicates that a given call may leave out (declared so clingo does not warn).
#defined at/2.            #defined personAt/2.      #defined inSocialRange/2.
#defined zone/2.          #defined robotFacing/2.   #defined humanFacingRobot/2.
#defined going/2.         #defined standing/1.      #defined detectedPeople/2.
#defined blocked/2.       #defined goal/1.
#defined person/1.        #defined said/2.

% Fluents true in the initial state, read off the sensor facts.
holds(at(r,L),0)       :- at(r,L).
holds(personAt(P,L),0) :- personAt(P,L).
holds(near(P),0)       :- inSocialRange(r,P).
holds(close(P),0)      :- zone(P,intimate).
holds(close(P),0)      :- zone(P,personal).
holds(faced(P),0)      :- robotFacing(r,P).
holds(attending(P),0)  :- humanFacingRobot(r,P).
holds(said(P,M),0)     :- said(P,M).         % said before a replan: not said again

% Someone walking straight at the robot will arrive on their own.
coming(P) :- going(P,r).

% People the plan is about; other people only constrain it (crowd, personal zones).
target(P) :- goal(deliver(P,_)).
target(P) :- goal(tell_where(P,_)).
target(P) :- goal(guide(P,_)).

message(P,M)        :- goal(deliver(P,M)).
message(P,where(S)) :- goal(tell_where(P,S)).

% The actions that exist for this instance.
action(goto(L))     :- location(L).
action(approach(P)) :- target(P).
action(face(P))     :- target(P).
action(say(P,M))    :- message(P,M).
action(point(P,S))  :- goal(tell_where(P,S)).
action(guide(P,L))  :- goal(guide(P,_)), location(L).
% The robot prefers to walk up to people; it waits for them only when it may not move.
action(wait)        :- coming(_), crowded.

% Actions that move the base (the social rules forbid them in a crowd).
motion(goto(L))     :- action(goto(L)).
motion(approach(P)) :- action(approach(P)).
motion(guide(P,L))  :- action(guide(P,L)).

#program step(t).

% Plans are sequences: exactly one action per step, so the horizon is the plan's length.
1 { occurs(A,t) : action(A) } 1.

% Helpers: did the base leave its place, or turn away from whoever it faced?
moved(t)  :- occurs(goto(_),t).
moved(t)  :- occurs(guide(_,_),t).
turned(t) :- occurs(A,t), motion(A).
turned(t) :- occurs(face(_),t).

% --- goto(L): drive along one free connection -----------------------------------------------
:- occurs(goto(L),t), holds(at(r,A),t-1), not edge(A,L).
:- occurs(goto(L),t), holds(at(r,A),t-1), blockedEdge(A,L).
holds(at(r,L),t) :- occurs(goto(L),t).

% --- approach(P): walk up to P, stopping in P's social zone -----------------------------------
% P must be where the robot is or one free connection away (the skill tracks P as they move).
reachable(P,t) :- holds(personAt(P,L),t-1), holds(at(r,L),t-1).
reachable(P,t) :- holds(personAt(P,L),t-1), holds(at(r,A),t-1), edge(A,L), not blockedEdge(A,L).
:- occurs(approach(P),t), not reachable(P,t).
:- occurs(approach(P),t), holds(near(P),t-1).          % already in social range: pointless
holds(near(P),t) :- occurs(approach(P),t).

% --- face(P): turn base and head towards P ---------------------------------------------------
:- occurs(face(P),t), not holds(near(P),t-1).
:- occurs(face(P),t), holds(faced(P),t-1).             % already facing: pointless
holds(faced(P),t) :- occurs(face(P),t).
% Expectation, checked at execution time: a person faced by a robot in their social zone
% turns to it. The say skill waits for humanFacingRobot and fails with a reason if it never comes.
holds(attending(P),t) :- occurs(face(P),t).

% --- wait: let someone who is walking at the robot arrive ------------------------------------
holds(near(P),t)      :- occurs(wait,t), coming(P).
holds(attending(P),t) :- occurs(wait,t), coming(P).

% --- point(P,S): point the arm at shop S while facing P --------------------------------------
:- occurs(point(P,_),t), not holds(faced(P),t-1).
% Suggest first, then point: the shop only makes sense once the person knows what to buy.
:- occurs(point(P,_),t), goal(deliver(P,M)), not holds(said(P,M),t-1).
holds(pointed(P,S),t) :- occurs(point(P,S),t).

% --- say(P,M): speak message M to P (who may hear it is a social rule, see social.lp) ------
holds(said(P,M),t) :- occurs(say(P,M),t).
% Where to buy comes after the suggestion itself, and while pointing at the shop.
:- occurs(say(P,where(S)),t), not holds(pointed(P,S),t-1).
:- occurs(say(P,where(_)),t), goal(deliver(P,M)), not holds(said(P,M),t-1).

% --- guide(P,L): walk one connection with P following ----------------------------------------
:- occurs(guide(P,L),t), holds(at(r,A),t-1), not edge(A,L).
:- occurs(guide(P,L),t), holds(at(r,A),t-1), blockedEdge(A,L).
:- occurs(guide(P,_),t), not holds(near(P),t-1).
holds(at(r,L),t)       :- occurs(guide(_,L),t).
holds(personAt(P,L),t) :- occurs(guide(P,L),t).
holds(near(P),t)       :- occurs(guide(P,_),t).

% --- inertia: one rule per fluent; what held keeps holding unless an action ends it ----------
holds(at(r,L),t)       :- holds(at(r,L),t-1), not moved(t).
holds(personAt(P,L),t) :- holds(personAt(P,L),t-1), not occurs(guide(P,_),t).
holds(near(P),t)       :- holds(near(P),t-1), not moved(t).
holds(close(P),t)      :- holds(close(P),t-1), not moved(t).
holds(faced(P),t)      :- holds(faced(P),t-1), not turned(t).
holds(attending(P),t)  :- holds(attending(P),t-1), not moved(t).
holds(pointed(P,S),t)  :- holds(pointed(P,S),t-1), not turned(t).
holds(said(P,M),t)     :- holds(said(P,M),t-1).

% Among plans of the same length prefer the shorter walk (ties between corridors otherwise
% make the choice arbitrary).
#minimize { D,t : occurs(goto(L),t), holds(at(r,A),t-1), dist(A,L,D) }.
#minimize { D,t : occurs(guide(_,L),t), holds(at(r,A),t-1), dist(A,L,D) }.

#program check(t).
#external query(t).

% The goals must hold at the horizon.
:- query(t), goal(deliver(P,M)),    not holds(said(P,M),t).
:- query(t), goal(tell_where(P,S)), not holds(said(P,where(S)),t).
:- query(t), goal(guide(P,L)),      not holds(personAt(P,L),t).

#show occurs/2.
#show speed/1.

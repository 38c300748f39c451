% Apprentice: reasoning over learned problem -> cause -> solution knowledge.
%
% This file is the static part. Two kinds of facts are added to it for each query:
%
%   Knowledge, compiled from the knowledge base (one block per triple T, see `apprentice rules`):
%     leads_to(T, Problem, Cause)     the problem makes the cause happen ("freeze" -> "cold get")
%     solves(T, Cause, Solution)      the solution avoids the cause   ("cold get" -> "coat wear")
%     support(T, N)                   N distinct people taught or confirmed T
%     in_context(T, Context)          T is about a context ("weather")
%
%   The instance, made fresh for each utterance:
%     said(Person, Concept, pos|neg)  the person stated a concept, or its negation
%     situation(Context, Concept)     what holds now ("weather", "rain")
%     activity(Person, Activity)      what the person is doing ("going_out")
%     present(Person)                 the person is talking to the robot
%     rejected(Person, Solution)      the person just turned this solution down
%     exposure(Context, Activity)     a situation in Context matters to people doing Activity
%     ambient(Context)                a situation in Context matters to everybody present
%
% Concepts are canonical keys (sorted lemmas), always string terms.

% A negated statement ("I am not freezing") raises nothing: only positive ones count.
stated(P, K) :- said(P, K, pos).

% A person is exposed to a context when an activity takes them into it, or when it is ambient.
exposed(P, C) :- activity(P, A), exposure(C, A).
exposed(P, C) :- present(P), ambient(C).

% A problem raises the risk of its cause, at depth 1, when the person states it...
risk(P, Cause, 1) :- stated(P, K), leads_to(_, K, Cause).
% ...or when the situation shows it and the person is exposed to that situation.
risk(P, Cause, 1) :- situation(C, K), exposed(P, C), leads_to(_, K, Cause).
% A stated concept that is itself a known cause is a risk of its own ("I will get cold").
risk(P, K, 0) :- stated(P, K), solves(_, K, _).

% Chains: a cause that is itself a problem raises its own causes (wet -> catch a cold).
% The depth bound keeps cyclic knowledge finite.
risk(P, Next, D + 1) :- risk(P, Cause, D), leads_to(_, Cause, Next), D < 5.

% The nearest depth at which each risk arises.
nearest(P, Cause, D) :- risk(P, Cause, _), D = #min { E : risk(P, Cause, E) }.

% Every known solution of a risk is a candidate, unless the person just rejected it.
candidate(P, T, Cause, S, D, N) :- nearest(P, Cause, D), solves(T, Cause, S), support(T, N),
                                   not rejected(P, S).

% The best suggestion: the nearest risk first, then the most support, then the oldest triple.
beaten(P, T2) :- candidate(P, T1, _, _, D1, _), candidate(P, T2, _, _, D2, _), D1 < D2.
beaten(P, T2) :- candidate(P, T1, _, _, D, N1), candidate(P, T2, _, _, D, N2), N1 > N2.
beaten(P, T2) :- candidate(P, T1, _, _, D, N), candidate(P, T2, _, _, D, N), T1 < T2.
suggest(P, T, Cause, S) :- candidate(P, T, Cause, S, _, _), not beaten(P, T).

% A known problem with no known solution: the robot knows the cause but cannot help yet.
unsolved(P, K, Cause) :- stated(P, K), leads_to(_, K, Cause), not candidate(P, _, Cause, _, _, _).

#show suggest/4.
#show candidate/6.
#show risk/3.
#show unsolved/3.

% Every input predicate may be empty in a given query; say so, so clingo does not warn.
#defined leads_to/3. #defined solves/3. #defined support/2. #defined in_context/2.
#defined said/3. #defined situation/2. #defined activity/2. #defined present/1.
#defined rejected/2. #defined exposure/2. #defined ambient/1.

% Apprentice: reasoning over learned problem -> cause -> solution knowledge.
%
% This file is the static part. Two kinds of facts are added to it for each query:
%
%   Knowledge, compiled from the knowledge base (one block per triple T, see `apprentice rules`):
%     leads_to(T, Problem, Cause)     the problem makes the cause happen ("freeze" -> "cold get")
%     comes_from(T, Problem, Origin)  the problem came from the origin, which happened before it
%                                     ("back hurt" <- "bag carry heavy"); a triple T has
%                                     leads_to or comes_from, never both
%     solves(T, Cause, Solution)      the solution avoids the cause   ("cold get" -> "coat wear"),
%                                     or keeps the origin from happening ("bag carry heavy" ->
%                                     "trolley use")
%     support(T, N)                   N distinct people taught or confirmed T
%     in_context(T, Context)          T is about a context ("weather")
%     unsafe(Concept)                 the safety screen flags a concept of T (nlp/safety.py)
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

% How far chains of causes are followed: the one depth bound. Python reads it from here
% (`rules.schema.MAX_DEPTH`) to choose which triples a query grounds.
#const max_depth = 5.

% Never suggest what is unsafe: a triple with a concept the safety screen flags ("drink bleach",
% an insult, a phone number), or has not screened yet, takes no part in any reasoning below, so
% it is never suggested, said as a known cause, or shown in an explanation, however it was
% learned (in a dialogue, pre-taught, imported).
blocked(T) :- leads_to(T, K, _), unsafe(K).
blocked(T) :- leads_to(T, _, K), unsafe(K).
blocked(T) :- solves(T, _, K), unsafe(K).
blocked(T) :- comes_from(T, K, _), unsafe(K).
blocked(T) :- comes_from(T, _, K), unsafe(K).

% What a person faces: what they state, and each situation they are exposed to.
faces(P, K) :- stated(P, K).
faces(P, K) :- situation(C, K), exposed(P, C).

% A problem raises the risk of its cause through a triple T: at depth 1 when the person faces the
% problem, and one deeper for each further link of a chain of causes (wet -> catch a cold). The
% depth bound keeps cyclic knowledge finite.
raises(P, T, Cause, 1) :- faces(P, K), leads_to(T, K, Cause), not blocked(T).
raises(P, T, Next, D + 1) :- raises(P, _, Cause, D), leads_to(T, Cause, Next), D < max_depth,
                             not blocked(T).
risk(P, Cause, D) :- raises(P, _, Cause, D).
% A stated concept that is itself a known cause is a risk of its own ("I will get cold").
risk(P, K, 0) :- stated(P, K), solves(T, K, _), not blocked(T).
% Where a problem the person faces came from is worth avoiding too, one link away like its
% consequence: what keeps the origin from happening helps against the problem ("My back hurts":
% carrying heavy bags -> use a trolley). An origin is no consequence: it raises nothing, so no
% chain goes on from it, and a problem that is only at risk (reached through a chain) has not
% happened, so its origins do not count.
risk(P, Origin, 1) :- faces(P, K), comes_from(T, K, Origin), not blocked(T).

% The nearest depth at which each risk arises.
nearest(P, Cause, D) :- risk(P, Cause, _), D = #min { E : risk(P, Cause, E) }.

% Every known solution of a risk is a candidate, unless the person just rejected it.
candidate(P, T, Cause, S, D, N) :- nearest(P, Cause, D), solves(T, Cause, S), support(T, N),
                                   not rejected(P, S), not blocked(T).

% The best suggestion: the nearest risk first, then the most support, then the oldest triple.
beaten(P, T2) :- candidate(P, T1, _, _, D1, _), candidate(P, T2, _, _, D2, _), D1 < D2.
beaten(P, T2) :- candidate(P, T1, _, _, D, N1), candidate(P, T2, _, _, D, N2), N1 > N2.
beaten(P, T2) :- candidate(P, T1, _, _, D, N), candidate(P, T2, _, _, D, N), T1 < T2.
suggest(P, T, Cause, S) :- candidate(P, T, Cause, S, _, _), not beaten(P, T).

% A known problem with no known solution: the robot knows the cause but cannot help yet.
unsolved(P, T) :- stated(P, K), leads_to(T, K, Cause), not blocked(T),
                  not candidate(P, _, Cause, _, _, _).
unsolved(P, T) :- stated(P, K), comes_from(T, K, Origin), not blocked(T),
                  not candidate(P, _, Origin, _, _, _).

#show suggest/4.
% What each person faces: retrieval asks for it first when a situation holds (rules/reasoner.py).
#show faces/2.
#show candidate/6.
#show risk/3.
#show unsolved/2.

% The chain, as explanations show it (`kb why`, the graph's text tree): every triple the
% reasoning used, once, at the nearest depth it took part, and the triple it is shown under.
% It is a part of its own, grounded only when an explanation asks for it.
#program explain.

% A link of a chain of causes takes part at the nearest depth it raised its cause...
link(P, T, D) :- raises(P, T, _, _), D = #min { E : raises(P, T, _, E) }.
part(P, T, D) :- link(P, T, D).
% ...a triple whose solution answers a risk, at that risk's depth...
part(P, T, D) :- candidate(P, T, _, _, D, _).
% ...and a triple that says where a stated cause comes from, at depth 0.
part(P, T, 0) :- stated(P, K), leads_to(T, _, K), not link(P, T, _), not blocked(T).
depth(P, T, D) :- part(P, T, _), D = #min { E : part(P, T, E) }.
% How it is there: as a link of the chain, or for its cause (a risk, a stated cause).
how(P, T, link) :- depth(P, T, D), link(P, T, D).
how(P, T, cause) :- depth(P, T, D), not link(P, T, D).
% A link one step deeper continues the oldest link whose cause is its problem...
continues(P, T, F) :- how(P, T, link), depth(P, T, D), D > 1, leads_to(T, K, _),
                      F = #min { G : how(P, G, link), depth(P, G, D - 1), leads_to(G, _, K) }.
% ...and a triple there for a risk stands beside the oldest link that raised it; a risk that is
% the origin of a faced problem was raised by no link, and its triple stands at the top.
raised_at(P, Cause, D) :- how(P, G, link), depth(P, G, D), leads_to(G, _, Cause).
beside(P, T, L) :- how(P, T, cause), depth(P, T, D), D > 0, solves(T, Cause, _),
                   raised_at(P, Cause, D),
                   L = #min { G : how(P, G, link), depth(P, G, D), leads_to(G, _, Cause) }.
under(P, T, F) :- continues(P, T, F).
under(P, T, F) :- beside(P, T, L), continues(P, L, F).
chain(P, T, D, F, H) :- depth(P, T, D), how(P, T, H), under(P, T, F).
chain(P, T, D, 0, H) :- depth(P, T, D), how(P, T, H), not under(P, T, _).

#show chain/5.

#program base.

% Every input predicate may be empty in a given query; say so, so clingo does not warn.
#defined leads_to/3. #defined comes_from/3. #defined solves/3. #defined support/2. #defined in_context/2.
#defined said/3. #defined situation/2. #defined activity/2. #defined present/1.
#defined rejected/2. #defined exposure/2. #defined ambient/1. #defined unsafe/1.

% ---------------------------------------------------------------------------------------------
% Knowledge derived from the semantic map. The map facts themselves (location/1, conn/2,
% dist/3, shop/1, sells/2, exit/1) are loaded by rules/mall/planner.py from data/mall.yaml.
% ---------------------------------------------------------------------------------------------

#program base.

% Connections can be walked both ways, and cost the same both ways.
edge(A,B) :- conn(A,B).
edge(B,A) :- conn(A,B).
dist(B,A,D) :- conn(A,B), dist(A,B,D).

% A blocked connection is blocked in both directions.
blockedEdge(A,B) :- blocked(A,B).
blockedEdge(B,A) :- blocked(A,B).

% Overlay rules evaluated in Prolog (paper §3.2, §4.3.2), with the connectives of
% tmo/logic/fuzzy.py: not(X) = 1-X, and = X*Y, or = 1-(1-X)(1-Y), implies = 1-X(1-Y).
%
% A rule arrives as a term built from its parsed form, never as text:
%   true, false, not(F), and([F, ...]), or([F, ...]), implies(F, G), pred(Name, Args)
% with Args a list of the variables s, a1, a2. Rules read holds/3 in a knowledge-base module KB:
%   KB:holds(Name, [s], D)          a state predicate in the current state
%   KB:holds(Name, [A], D)          an action predicate of action index A
%   KB:holds(Name, [A1, A2], D)     a relation
%   KB:holds(Name, [s, A], D)       a state-action predicate
% The agent keeps these as KB:fact/3 (the state's replaced at each new state); users may add
% clauses for holds/3 of their own predicates. What holds nowhere has degree 0.

:- module(tmo_overlays, [degree/4, post_vector/4, post_matrix/4, open_kb/1, remember/4,
                         remember_all/4, forget_state/1, close_kb/1, add_clauses/2]).

% The agent's facts are fact/3 in the knowledge base; holds/3 is what rules read: the facts,
% and whatever clauses the user adds for holds/3 (which forget_state/1 never touches).
open_kb(KB) :-
    dynamic(KB:fact/3),
    dynamic(KB:holds/3),
    assertz(KB:(holds(Name, Args, D) :- fact(Name, Args, D))).

% A user's file of holds/3 clauses, added to the knowledge base beside its facts (consulting
% would redefine holds/3 and drop them). Directives in the file are not run.
add_clauses(KB, File) :-
    setup_call_cleanup(open(File, read, In), add_terms(KB, In), close(In)).
add_terms(KB, In) :-
    read_term(In, Term, []),
    (   Term == end_of_file -> true
    ;   Term = (:- _) -> add_terms(KB, In)
    ;   assertz(KB:Term), add_terms(KB, In)
    ).

% The knowledge base's facts, kept up to date by the agent: one, or many given as three lists.
remember(KB, Name, Args, D) :- assertz(KB:fact(Name, Args, D)).
remember_all(KB, Names, Argss, Ds) :- maplist(remember(KB), Names, Argss, Ds).
forget_state(KB) :-
    retractall(KB:fact(_, [s], _)),
    retractall(KB:fact(_, [s, _], _)).

% A knowledge base that is no longer used: every clause it holds goes, so its memory is reclaimed.
close_kb(KB) :-
    retractall(KB:fact(_, _, _)),
    retractall(KB:holds(_, _, _)),
    abolish(KB:fact/3),
    abolish(KB:holds/3).

degree(_, true, _, 1.0).
degree(_, false, _, 0.0).
degree(KB, not(F), Env, D) :-
    degree(KB, F, Env, X), D is 1.0 - X.
degree(KB, and(Fs), Env, D) :-
    foldl(degree_and(KB, Env), Fs, 1.0, D).
degree(KB, or(Fs), Env, D) :-
    foldl(degree_nor(KB, Env), Fs, 1.0, Nor), D is 1.0 - Nor.
degree(KB, implies(F, G), Env, D) :-
    degree(KB, F, Env, X), degree(KB, G, Env, Y), D is 1.0 - X * (1.0 - Y).
degree(KB, pred(Name, Args), env(A1, A2), D) :-
    maplist(bind(A1, A2), Args, Bound),
    (   KB:holds(Name, Bound, D0) -> D is float(D0) ; D = 0.0 ).

% and = X*Y*..., or = 1 - (1-X)(1-Y)...: folded left to right, as tmo/logic/fuzzy.py does.
degree_and(KB, Env, F, Acc, D) :- degree(KB, F, Env, X), D is Acc * X.
degree_nor(KB, Env, F, Acc, D) :- degree(KB, F, Env, X), D is Acc * (1.0 - X).

bind(_, _, s, s).
bind(A1, _, a1, A1).
bind(_, A2, a2, A2).

% l_post over every action a1 (for a fixed a2, unused when the rule has none).
post_vector(KB, F, N, Ds) :-
    Last is N - 1,
    findall(D, (between(0, Last, A), degree(KB, F, env(A, none), D)), Ds).

% l_post over every pair [a1][a2].
post_matrix(KB, F, N, Rows) :-
    Last is N - 1,
    findall(Row,
            ( between(0, Last, A1),
              findall(D, (between(0, Last, A2), degree(KB, F, env(A1, A2), D)), Row) ),
            Rows).

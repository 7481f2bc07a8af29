% Goal, over one state: every switch is lit.

dark(S) :- switch(S), not lit(S).
goal    :- not dark(_).

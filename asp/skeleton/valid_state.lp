% Legal states: any switches lit, the hand at one switch or at none.  Each answer set is one state.

{ lit(S) : switch(S) }.
{ at(A, switch, S) : switch(S) } 1 :- hand(A).

#show.
#show lit/1.
#show at/3.

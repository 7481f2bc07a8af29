% Scenario one_lit: initial state as fluent facts.

title("Switch s1 lit, the hand at it.").

lit(s1).
at(hand1,switch,s1).

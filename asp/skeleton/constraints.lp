% Ground-truth constraints: `:- ACTION, BODY.`

% A lit switch is not pressed again.
:- press(A, switch, S), lit(S).

% Head of the precondition task of press.
#modeh(press(var(hand),switch,var(switch))).

% Head of the precondition task of move_switch.
#modeh(move(var(hand),switch,var(switch))).

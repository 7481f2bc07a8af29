% Heads of the effect tasks: initiated_F / terminated_F stand for initiated(F) / terminated(F).
#modeh(initiated_at(var(hand),switch,var(switch))).
#modeh(terminated_at(var(hand),switch,var(switch))).
#modeh(initiated_lit(var(switch))).
#modeh(terminated_lit(var(switch))).

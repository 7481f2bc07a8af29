% Body language of every precondition task, read together with <kind>.las.
#modeb(1, hand(var(hand))).
#modeb(1, switch(var(switch))).
#modeb(1, at(var(hand),switch,var(switch))).
#modeb(1, lit(var(switch))).
#modeb(1, somewhere(var(hand))).
#maxv(2).
#max_penalty(20).

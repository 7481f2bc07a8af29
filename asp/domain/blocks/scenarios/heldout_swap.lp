% Held-out scenario heldout_swap: initial state as fluent facts, the task as goal_on/2 facts.

title("Held out: red on green and blue on yellow with the tip at blue; swap the tops.").

on(green,table,left).
on(red,block,green).
on(yellow,table,middle).
on(blue,block,yellow).
at(arm1,block,blue).
goal_on(red,yellow).
goal_on(blue,green).

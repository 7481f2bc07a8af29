% Held-out scenario heldout_four: initial state as fluent facts, the task as goal_on/2 facts.

title("Held out: four blocks, yellow on blue; build one tower red on green on blue on yellow.").

on(red,table,left).
on(green,table,middle).
on(blue,table,right).
on(yellow,block,blue).
goal_on(red,green).
goal_on(green,blue).
goal_on(blue,yellow).

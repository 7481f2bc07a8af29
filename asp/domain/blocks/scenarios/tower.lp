% Scenario tower (number 1): initial state as fluent facts, the task as goal_on/2 facts.

title("Three blocks on the table; build the tower red on green on blue.").
number(1).

on(red,table,left).
on(green,table,middle).
on(blue,table,right).
goal_on(red,green).
goal_on(green,blue).

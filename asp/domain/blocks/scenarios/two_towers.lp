% Scenario two_towers (number 3): initial state as fluent facts, the task as goal_on/2 facts.

title("Red on yellow and blue on green; rebuild them as red on green and blue on yellow.").
number(3).

on(yellow,table,left).
on(red,block,yellow).
on(green,table,middle).
on(blue,block,green).
goal_on(red,green).
goal_on(blue,yellow).

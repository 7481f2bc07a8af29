% Scenario reverse (number 2): initial state as fluent facts, the task as goal_on/2 facts.

title("A tower red on green on blue stands on the left spot; build it upside down. The gripper starts closed.").
number(2).

closed_gripper(arm1).
on(blue,table,left).
on(green,block,blue).
on(red,block,green).
goal_on(blue,green).
goal_on(green,red).

% Held-out scenario heldout_held: initial state as fluent facts, the task as goal_on/2 facts.

title("Held out: the arm carries the yellow block over the right spot; build green on yellow on red.").

at(arm1,block,yellow).
closed_gripper(arm1).
over(arm1,spot,right).
on(red,table,left).
on(green,table,middle).
goal_on(yellow,red).
goal_on(green,yellow).

% Scenario dark (number 1): initial state as fluent facts.

title("Both switches dark, the hand at none.").
number(1).

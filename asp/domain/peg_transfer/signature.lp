% Signature of the peg-transfer domain: sorts, fluents F and actions L.
% Constants follow the real dVRK recordings: grey pegs are white1..white4.

arm(psm1; psm2).
other(psm1, psm2).
other(psm2, psm1).
object(ring; peg).

ring_color(red; green; blue; yellow).
grey(white1; white2; white3; white4).
peg_color(C) :- ring_color(C).
peg_color(C) :- grey(C).

% Environmental fluents F.
fluent(at(A, ring, C))            :- arm(A), ring_color(C).
fluent(at(A, peg, P))             :- arm(A), peg_color(P).
fluent(at(A, center))             :- arm(A).
fluent(placed(ring, C, peg, P))   :- ring_color(C), peg_color(P).
fluent(closed_gripper(A))         :- arm(A).
fluent(reachable(A, ring, C))     :- arm(A), ring_color(C).
fluent(reachable(A, peg, P))      :- arm(A), peg_color(P).

% Actions L (at most one per time step).
action(move(A, ring, C))          :- arm(A), ring_color(C).
action(move(A, peg, P))           :- arm(A), peg_color(P).
action(move(A, center, C))        :- arm(A), ring_color(C).
action(grasp(A, ring, C))         :- arm(A), ring_color(C).
action(release(A))                :- arm(A).
action(extract(A, ring, C))       :- arm(A), ring_color(C).

# Example 3.11 as Fig 3.22 prints it: both grabbers request GRAB(t0), then GRAB(t1).
# The prose says grabberBA1 "attempts at grabbing t1 and t2" and that "grabberBA0
# grabbing t0, then grabberBA1 grabs t1" — a run the printed code cannot make under FCFS
# (Def 3.4, which the thesis assumes throughout): grabberBA1's GRAB(t1) waits behind its
# own GRAB(t0), which grabberBA0 took.  The invariant says the prose's configuration —
# t0 in bag0 and t1 in bag1 — is never reached.
system ex3_11_fig3_22;
model "../fig3_20_tokens.bgm";
locality HOST, CHILDREN(PARENT(HOST));
invariant not_the_prose_run =
  !(contains(observe(bag0, "CHILDREN(HOST)"), t0) && contains(observe(bag1, "CHILDREN(HOST)"), t1));

bigactor grabberBA0 hosted_at bag0 {
  control(GRAB(t0));
  control(GRAB(t1));
}

bigactor grabberBA1 hosted_at bag1 {
  control(GRAB(t0));
  control(GRAB(t1));
}

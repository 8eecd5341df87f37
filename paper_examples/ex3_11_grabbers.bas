# Example 3.11 (Figs 3.22, 3.23): two token grabbers race for t1.  grabberBA0 grabs t0,
# grabberBA1 grabs t1, and grabberBA0's request for t1 can no longer be served.
# (The prose has grabberBA1 after t1 and t2; Fig 3.22's code has t0 and t1 for both:
# both race the same way.)
system ex3_11_grabbers;
model "fig3_20_tokens.bgm";
nodes t1;
locality HOST, CHILDREN(PARENT(HOST));

bigactor grabberBA0 hosted_at bag0 {
  control(GRAB(t0));
  control(GRAB(t1));
}

bigactor grabberBA1 hosted_at bag1 {
  control(GRAB(t1));
  control(GRAB(t2));
}

# Example 3.1 as Fig 3.2 prints a1: "react{ case msg => control(MOVE_HOST_TO(obs)) }" —
# obs is a0's variable, not a1's; the prose beside it says MOVE_HOST_TO(msg), which
# paper_examples/ex3_1_robots.bas uses.  As printed, a1's behaviour names nothing.
system ex3_1_fig3_2;
model "../../fig3_1_robots.bgm";

bigactor a0 hosted_at robot0 {
  observe(PARENT(HOST));
  ready(obs);
  send(a1, obs);
  spawn at robot2 {
    control(MOVE_HOST_TO(first(nodes(obs))));
  }
}

bigactor a1 hosted_at robot1 {
  ready(msg);
  control(MOVE_HOST_TO(first(nodes(obs))));
}

# Example 3.1 (Figs 3.1-3.3): a0 gathers the robots where its host is.  It observes
# its host's parent, tells a1, and creates a2, which migrates to robot2; a1 and a2
# then move their hosts there.
system ex3_1_robots;
model "fig3_1_robots.bgm";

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
  control(MOVE_HOST_TO(first(nodes(msg))));
}

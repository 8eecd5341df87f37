# Example 3.10 (Figs 3.20, 3.21): the misbehaved token grabber.  The bigraph has no
# token t1, so the request to grab it can never be served: the execution reaches an
# unsafe configuration.
system ex3_10_grabber;
model "fig3_20_tokens.bgm";
bigraph { room:Room.(bag0:Bag | t0:Token) }
locality HOST, CHILDREN(PARENT(HOST));

bigactor grabberBA hosted_at bag0 {
  control(GRAB(t0));
  control(GRAB(t1));
}

# The feedback bigActor of thm3_2_feedback.bas, except that it stops after one grab.
# It is still a single feedback bigActor under FCFS from a safe c0 with η = μ = ∅, but
# with D5 it may end before its request is served, which then waits for ever:
# Theorem 3.2's conclusion fails (with `--keep-hosts`, departing from D5, it holds).
system thm3_2_ends;
model "fig3_20_tokens.bgm";
bigraph { room:Room.(bag0:Bag | t0:Token) }
locality HOST, CHILDREN(PARENT(HOST));

bigactor grabber hosted_at bag0 {
  observe(CHILDREN(PARENT(HOST)));
  ready(obs);
  tokens = nodes(obs, Token);
  if !empty(tokens) {
    control(GRAB(first(tokens)));
  }
}

# The feedback bigActor of thm3_2_feedback.bas, except that it stops after one grab.
# It is still a single feedback bigActor under FCFS from a safe c0 with η = μ = ∅.  It
# may end before its request is served: with ⟨nil⟩ keeping the host (Fig 3.13, the
# default) the request is still served and Theorem 3.2 holds; under the former D5
# (`--reading nil=drop-host`) the request loses its host and waits for ever, and with
# "at most one bigActor" for Thm 3.2's α_i = {a} the conclusion fails.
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

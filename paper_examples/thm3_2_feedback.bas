# A feedback bigActor in the style of Fig 5.10, over the grabbers' world: it observes
# what is beside its host and grabs a token only when it has just seen one.  A single
# feedback bigActor, served first come first served, from a safe c0 with η = μ = ∅:
# Theorem 3.2's hypotheses, and its conclusion holds.
system thm3_2_feedback;
model "fig3_20_tokens.bgm";
bigraph { room:Room.(bag0:Bag | t0:Token | t1:Token) }
locality HOST, CHILDREN(PARENT(HOST));

bigactor grabber hosted_at bag0 {
  loop {
    observe(CHILDREN(PARENT(HOST)));
    ready(obs);
    tokens = nodes(obs, Token);
    if !empty(tokens) {
      control(GRAB(first(tokens)));
    }
  }
}

# A grabber that grabs what it sees, then asks for t1 without looking: there is no t1,
# the request waits for ever (Def 3.10: not safe).  It then waits for a message,
# so it stays the single bigActor Thm 3.2 speaks of.  Feedback (Def 3.12 (2): an ⟨obs⟩
# between two requests) is what excludes the second request.
system blind_second;
model "../../paper_examples/fig3_20_tokens.bgm";
bigraph { room:Room.(bag0:Bag | t0:Token) }
locality HOST, CHILDREN(PARENT(HOST));

bigactor grabber hosted_at bag0 {
  observe(CHILDREN(PARENT(HOST)));
  ready(obs);
  control(GRAB(first(nodes(obs, Token))));
  control(GRAB(t1));
  ready(done);
}
